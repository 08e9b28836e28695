## Test suite.  Three kinds:
##  unit/    *.cc + *.output   small programs linking suture_core (geometry,
##                             materials, constraints, output writer)
##  scenes/  *.prm + *.output  end-to-end runs of the `suture` program in its
##                             deterministic test mode (TEST_TARGET)
##  input/   *.prm             bad input: the program must exit non-zero with a
##                             message that names the entry, and write nothing
set(TEST_LIBRARIES suture_core)
set(TEST_TARGET suture)

add_subdirectory(unit)
add_subdirectory(scenes)
add_subdirectory(input)
add_subdirectory(output)
