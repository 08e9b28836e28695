## Output read back by an independent VTU reader (Debian's python3-meshio, in
## the system python3, not a pyenv one earlier on PATH).
if(NOT SUTURE_SYSTEM_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: apt-get install -y python3-meshio")
endif()

# The writer on a known field (series written by unit/output_series).
add_test(NAME output/homogeneous_series_readback
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_series.py
    homogeneous ${CMAKE_BINARY_DIR}/tests/unit/output_series.${SUTURE_BUILD_SUFFIX}/series
    0.1 -0.05 1e6 0.4)
set_tests_properties(output/homogeneous_series_readback PROPERTIES
  FIXTURES_REQUIRED unit_output_series)

# A run of the program (series written by scenes/v_wound_reference).
add_test(NAME output/run_series_readback
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_series.py
    run ${CMAKE_BINARY_DIR}/tests/scenes/v_wound_reference.${SUTURE_BUILD_SUFFIX}/runs/v_wound_reference 29)
set_tests_properties(output/run_series_readback PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_reference)

# The figure command on the same run: PNGs of the declared sizes, and the
# values it reports read back from the VTU equal the run's table.
add_test(NAME output/figures
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py
    ${CMAKE_SOURCE_DIR}/scripts
    ${CMAKE_BINARY_DIR}/tests/scenes/v_wound_reference.${SUTURE_BUILD_SUFFIX}/runs/v_wound_reference)
set_tests_properties(output/figures PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_reference)

# The figure command on a 3D run on 2 ranks (.pvtu pieces, the front face
# z = 0), in PNG, PDF and SVG (series written by scenes/v_wound_3d_sutures
# on 2 ranks).
add_test(NAME output/figures_3d_two_ranks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py
    ${CMAKE_SOURCE_DIR}/scripts
    ${CMAKE_BINARY_DIR}/tests/scenes/v_wound_3d_sutures.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/v_wound_3d_sutures
    --front-face)
set_tests_properties(output/figures_3d_two_ranks PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_3d_sutures_two_ranks)

suture_private_mpi_folders()
