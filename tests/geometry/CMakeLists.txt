cglab_test(geometry_tests SOURCES surfaces_test.cpp DEPS cglab::geometry)
