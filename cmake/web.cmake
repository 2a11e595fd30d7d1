# The browser build (docs/reference.md, "Browser build"): under Emscripten the desktop
# packages are replaced by what the web offers — GLFW and WebGL 2 from Emscripten's ports, stb's
# headers from Debian's libstb-dev compiled here (Debian ships the implementation only as a .so),
# and Dear ImGui built from the sources of Debian's imgui source package (CGLAB_IMGUI_SOURCE_DIR,
# fetched by scripts/web.sh). The targets keep the desktop names, so src/*/CMakeLists.txt link the
# same libraries in both builds.
set(CGLAB_IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui sources (imgui.cpp, backends/), the version of libimgui-dev")
if(NOT EXISTS ${CGLAB_IMGUI_SOURCE_DIR}/imgui.cpp)
  message(FATAL_ERROR "CGLAB_IMGUI_SOURCE_DIR='${CGLAB_IMGUI_SOURCE_DIR}' holds no imgui.cpp (scripts/web.sh fetches it)")
endif()
set(CGLAB_WEB_THREADS ON CACHE BOOL "Build with -pthread (needs cross-origin isolation where it is served)")
set(CGLAB_WEB_SIMD ON CACHE BOOL "Compile with WebAssembly SIMD")

# Threads are a compile-and-link flag for every object under Emscripten (shared memory).
if(CGLAB_WEB_THREADS)
  add_compile_options(-pthread)
  add_link_options(-pthread)
endif()
# WebAssembly SIMD (128-bit lanes; Emscripten 3.1.6 and every current browser have it) for every
# object: the hot loops the page is measured on (`?bench=`, README "In the browser") have SIMD128
# forms (src/core/vector128.h), and clang vectorises the rest, such as the raster's spans and the
# particles lab's colour and vertex arrays.
if(CGLAB_WEB_SIMD)
  add_compile_options(-msimd128)
endif()
# Saturating float-to-int conversions (i32.trunc_sat; every browser with SIMD has them): without
# them each static_cast<int>(float) is a range test and a branch around the trapping conversion,
# in the per-pixel loops of the raster, the splat layer's sprites and the ray tracer's tiles.
# (Bulk memory, which -pthread brings, cannot be named without it: wasm-ld 14 then refuses
# thread-local storage without atomics.)
add_compile_options(-mnontrapping-fptoint)
add_link_options(-mnontrapping-fptoint)
# Exceptions carry cglab's error messages (cglab::Error) and are off by default in Emscripten.
# Emscripten 3.1.6 cannot catch WebAssembly's own exceptions in a -pthread program (the throw
# reaches JavaScript uncaught), so the threaded page uses its JavaScript-based exceptions; the
# single-threaded page uses WebAssembly's, which spare each call that may throw a round trip
# through JavaScript. Its objects are therefore compiled apart (scripts/web.sh, build-web/single):
# the threaded objects linked without threads trapped at every throw (their invoke wrappers saw no
# throw flag set and ran on past __cxa_throw).
if(CGLAB_WEB_THREADS)
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
else()
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions)
endif()
find_package(Threads REQUIRED)

# GL and the window: Emscripten's GLFW 3 on a WebGL 2 context. The legacy calls the labs make are
# emulated by cglab's own shims (src/gl/web/), not by LEGACY_GL_EMULATION.
add_library(cglab_web_gl INTERFACE)
target_link_options(cglab_web_gl INTERFACE -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
add_library(OpenGL::GL ALIAS cglab_web_gl)
add_library(OpenGL::EGL ALIAS cglab_web_gl)
add_library(glfw ALIAS cglab_web_gl)

# stb: Debian's headers; the implementation compiled once here.
find_path(CGLAB_STB_INCLUDE_DIR stb_image.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(cglab_web_stb STATIC ${PROJECT_SOURCE_DIR}/src/web/stb_implementation.c)
target_include_directories(cglab_web_stb SYSTEM PUBLIC ${CGLAB_STB_INCLUDE_DIR})
add_library(PkgConfig::STB ALIAS cglab_web_stb)

# Dear ImGui with its GLFW and OpenGL 3 (WebGL 2 / GLSL ES 3.00) backends.
set(IMGUI_INCLUDEDIR ${CGLAB_IMGUI_SOURCE_DIR})
add_library(cglab_web_imgui STATIC
  ${CGLAB_IMGUI_SOURCE_DIR}/imgui.cpp ${CGLAB_IMGUI_SOURCE_DIR}/imgui_draw.cpp ${CGLAB_IMGUI_SOURCE_DIR}/imgui_tables.cpp
  ${CGLAB_IMGUI_SOURCE_DIR}/imgui_widgets.cpp ${CGLAB_IMGUI_SOURCE_DIR}/imgui_demo.cpp
  ${CGLAB_IMGUI_SOURCE_DIR}/backends/imgui_impl_glfw.cpp ${CGLAB_IMGUI_SOURCE_DIR}/backends/imgui_impl_opengl3.cpp)
target_include_directories(cglab_web_imgui SYSTEM PUBLIC ${CGLAB_IMGUI_SOURCE_DIR} ${CGLAB_IMGUI_SOURCE_DIR}/backends)
target_link_libraries(cglab_web_imgui PUBLIC cglab_web_gl)
add_library(PkgConfig::IMGUI ALIAS cglab_web_imgui)

# md4c, the about pages' Markdown parser, from the sources of Debian's md4c source package
# (CGLAB_MD4C_SOURCE_DIR, fetched by scripts/web.sh), the version of libmd4c-dev.
set(CGLAB_MD4C_SOURCE_DIR "" CACHE PATH "md4c sources (src/md4c.c), the version of libmd4c-dev")
if(NOT EXISTS ${CGLAB_MD4C_SOURCE_DIR}/src/md4c.c)
  message(FATAL_ERROR "CGLAB_MD4C_SOURCE_DIR='${CGLAB_MD4C_SOURCE_DIR}' holds no src/md4c.c (scripts/web.sh fetches it)")
endif()
add_library(cglab_web_md4c STATIC ${CGLAB_MD4C_SOURCE_DIR}/src/md4c.c)
target_include_directories(cglab_web_md4c SYSTEM PUBLIC ${CGLAB_MD4C_SOURCE_DIR}/src)
add_library(PkgConfig::MD4C ALIAS cglab_web_md4c)

# Where the page's files go. Deferred to the end of the top-level CMakeLists.txt, when the cglab
# target exists.
function(cglab_web_targets)
  if(NOT TARGET cglab)
    return()
  endif()
  get_target_property(output_dir cglab RUNTIME_OUTPUT_DIRECTORY)
  if(CGLAB_WEB_THREADS)
    # The service worker that gives a page from a plain static server cross-origin isolation.
    configure_file(${PROJECT_SOURCE_DIR}/src/web/coi-serviceworker.js ${output_dir}/coi-serviceworker.js COPYONLY)
  else()
    # The single-threaded page, for browsers that give the page no cross-origin isolation and so no
    # SharedArrayBuffer (README "In the browser"): cglab-single.js + .wasm + .data, which
    # scripts/web.sh copies beside the threaded page.
    set_target_properties(cglab PROPERTIES OUTPUT_NAME cglab-single)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL cglab_web_targets)
