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
set(TEST_LIBRARIES suture_core)
set(TEST_TARGET suture)
string(TOLOWER "${CMAKE_BUILD_TYPE}" SUTURE_BUILD_SUFFIX)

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
