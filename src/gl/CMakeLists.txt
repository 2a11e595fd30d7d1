# gl/ — the only library that includes GL, EGL or GLFW headers.
file(GLOB CGLAB_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cglab_library(gl SOURCES ${CGLAB_GL_SOURCES} DEPS cglab::core cglab::helicopter OpenGL::GL OpenGL::EGL glfw)
