## Test suite.  Kinds:
##  unit/    *.cc + *.output   small programs linking suture_core (geometry,
##                             output writer, ...)
##  scenes/  *.prm + *.output  end-to-end runs of the `suture` program in its
##                             deterministic test mode (TEST_TARGET)
##  input/                     bad input: exit code 2, a message naming the
##                             entry, the value and what is allowed, no file
##                             written
##  output/                    VTU series read back by an independent reader
##  parameters/*.prm           every shipped parameter file parses and meshes
# the scripts need Debian's numpy and meshio, not a python earlier on PATH
find_program(SUTURE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(TEST_LIBRARIES suture_core)
set(TEST_TARGET suture)
string(TOLOWER "${CMAKE_BUILD_TYPE}" SUTURE_BUILD_SUFFIX)

# Open MPI keeps a session folder per user under one temporary base; two
# runs starting and ending at the same moment race on it ("A call to mkdir
# was unable to create the desired directory ... jf.0", open-mpi/ompi#8510).
# Every test gets a base folder of its own in the build tree.  Each test
# directory calls this after declaring its tests.
function(suture_private_mpi_folders)
  get_directory_property(_tests TESTS)
  foreach(_test ${_tests})
    get_property(_n GLOBAL PROPERTY SUTURE_MPI_FOLDER_COUNT)
    if(NOT _n)
      set(_n 0)
    endif()
    math(EXPR _n "${_n} + 1")
    set_property(GLOBAL PROPERTY SUTURE_MPI_FOLDER_COUNT ${_n})
    set(_folder ${CMAKE_BINARY_DIR}/mpi_tmp/${_n})
    file(MAKE_DIRECTORY ${_folder})
    set_property(TEST ${_test} APPEND PROPERTY
      ENVIRONMENT OMPI_MCA_orte_tmpdir_base=${_folder})
  endforeach()
endfunction()

add_subdirectory(unit)
add_subdirectory(scenes)
add_subdirectory(input)
add_subdirectory(output)

file(GLOB _shipped CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/parameters/*.prm)
foreach(_prm ${_shipped})
  get_filename_component(_name ${_prm} NAME_WE)
  add_test(NAME parameters/${_name}
    COMMAND $<TARGET_FILE:suture> --check ${_prm})
  set_tests_properties(parameters/${_name} PROPERTIES
    PASS_REGULAR_EXPRESSION "parameters and mesh OK")
endforeach()

# The quick-start command takes a parameter file relative to where it is
# given (not to the repository) and passes what follows `--` to the
# program: run from a scratch folder on a copy of the default scene, with
# `-- --check` (the Debug build, so that it builds nothing new).
add_test(NAME scripts/run_relative_path
  COMMAND bash -c "rm -rf run_sh && mkdir -p run_sh/sub && cp ${CMAKE_SOURCE_DIR}/parameters/v_wound.prm run_sh/sub/mine.prm && cd run_sh && SUTURE_RUN_BUILD=${SUTURE_BUILD_SUFFIX} bash ${CMAKE_SOURCE_DIR}/scripts/run.sh sub/mine.prm -- --check"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(scripts/run_relative_path PROPERTIES
  PASS_REGULAR_EXPRESSION "run_sh/sub/mine.prm: parameters and mesh OK")

# A benchmark's --work folder removes only the files it listed itself.
add_test(NAME scripts/benchmark_work_folder
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_work_folder.py
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/benchmark_work_folder)

# Every test that reads another test's run declares it as a fixture, so
# that any `ctest -R` subset passes on a fresh build.
add_test(NAME tests/fixtures_declared
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_fixtures.py
    ${CMAKE_BINARY_DIR})

suture_private_mpi_folders()
