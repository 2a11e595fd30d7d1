cglab_test(gl_headless_tests SOURCES headless_test.cpp DEPS cglab::gl)
