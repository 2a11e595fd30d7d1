# gl/ — the only library that includes GL, EGL or GLFW headers.
file(GLOB CGLAB_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(EMSCRIPTEN)
  # The browser: a WebGL 2 context on the page's canvas instead of EGL, and the legacy-GL shims
  # (src/gl/web/, included through gl.h) that draw the labs' fixed-function calls with shaders.
  list(REMOVE_ITEM CGLAB_GL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/headless_context.cpp)
  file(GLOB CGLAB_GL_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*.cpp)
  list(APPEND CGLAB_GL_SOURCES ${CGLAB_GL_WEB_SOURCES})
endif()
cglab_library(gl SOURCES ${CGLAB_GL_SOURCES} DEPS cglab::core cglab::geometry OpenGL::GL OpenGL::EGL glfw)
