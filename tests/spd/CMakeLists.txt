# Tests of src/spd (the Standard Procedural Databases generators, issue 13) and of `cglab spd`.
cglab_test(spd_tests SOURCES generators_test.cpp DEPS cglab::spd cglab::raytrace)
cglab_test(spd_cli_tests SOURCES cli_test.cpp DEPS cglab::spd)
add_dependencies(spd_cli_tests cglab)
