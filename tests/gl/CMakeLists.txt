# gl/ tests, each with a headless EGL context (no display needed).
cglab_test(gl_headless_tests SOURCES headless_test.cpp DEPS cglab::gl)
# core_gl_matrix_tests: core/math's frustum()/look_at() against Mesa's glFrustum/gluLookAt read back.
# GLU (libglu1-mesa-dev) is used by this test only, as the gluLookAt oracle.
find_library(CGLAB_GLU_LIBRARY GLU REQUIRED)
cglab_test(core_gl_matrix_tests SOURCES projection_readback_test.cpp DEPS cglab::gl ${CGLAB_GLU_LIBRARY})
