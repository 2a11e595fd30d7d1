# Tests of Assignment 2 (rotations): the schemes against Eigen (tests only), the lab's model without
# GL, GL read-back and the matrix-stack trace, the dump.
find_package(Eigen3 REQUIRED NO_MODULE)
cglab_test(rotations_schemes_tests SOURCES schemes_test.cpp DEPS cglab::rotations Eigen3::Eigen)
cglab_test(rotations_model_tests SOURCES model_test.cpp DEPS cglab::rotations_model Eigen3::Eigen)
cglab_test(rotations_gl_tests SOURCES gl_readback_test.cpp DEPS cglab::rotations_view Eigen3::Eigen)
cglab_test(rotations_dump_tests SOURCES dump_command_test.cpp DEPS cglab::core Eigen3::Eigen)
add_dependencies(rotations_dump_tests cglab)
cglab_test(rotations_lab_tests SOURCES lab_test.cpp DEPS cglab::rotations_view)
