# Tests of src/raytrace (Assignment 4) and of `cglab raytrace render`.
cglab_test(raytrace_tests
  SOURCES primitives_test.cpp scene_parser_test.cpp render_test.cpp bvh_test.cpp spd_test.cpp
  DEPS cglab::raytrace)
cglab_test(raytrace_cli_tests SOURCES cli_test.cpp DEPS cglab::core)
add_dependencies(raytrace_cli_tests cglab)
cglab_test(raytrace_lab_tests SOURCES raytrace_lab_test.cpp DEPS cglab::labs)
