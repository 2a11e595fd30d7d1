# Tests of Assignment 2 (rotations): the schemes against Eigen (tests only), GL read-back, the dump.
find_package(Eigen3 REQUIRED NO_MODULE)
cglab_test(rotations_schemes_tests SOURCES schemes_test.cpp DEPS cglab::rotations Eigen3::Eigen)
