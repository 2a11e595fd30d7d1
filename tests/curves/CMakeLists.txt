cglab_test(curves_tests
  SOURCES bezier_curve_test.cpp bezier_construction_test.cpp curve_file_test.cpp curve_command_test.cpp
  DEPS cglab::curves)
