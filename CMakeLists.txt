# cglab — a computer-graphics lab in one C++ program.
# Layers, bottom to top: core <- logic libraries <- gl <- labs <- app (see ARCHITECTURE in README).
cmake_minimum_required(VERSION 3.25)
project(cglab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CGLAB_TESTS "Build the GoogleTest suite" ON)
option(CGLAB_BENCH "Build Google Benchmark programs" ON)
option(CGLAB_FUZZ "Build libFuzzer targets (clang only)" OFF)

include(cmake/cglab.cmake)

# ccache, when installed, caches compiles across build folders and worktrees (set base_dir in its
# config to share them); the build is the same without it.
find_program(CGLAB_CCACHE ccache)
if(CGLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER AND NOT EMSCRIPTEN)
  set(CMAKE_C_COMPILER_LAUNCHER ${CGLAB_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CGLAB_CCACHE})
endif()

if(EMSCRIPTEN)
  # The browser build (scripts/web.sh): the same libraries, the web's GL/GLFW/ImGui, no tests.
  set(CGLAB_TESTS OFF)
  set(CGLAB_BENCH OFF)
  include(cmake/web.cmake)
else()
  find_package(PkgConfig REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(glfw3 3.3 REQUIRED)
  find_package(Threads REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(MD4C REQUIRED IMPORTED_TARGET md4c)
endif()

include(GNUInstallDirs)
# Logic libraries (no GL). Each folder owns its CMakeLists.txt.
set(CGLAB_LOGIC_LIBRARIES core geometry homework raster rotations helicopter flight raytrace particles splat curves spd video exercise)
foreach(lib IN LISTS CGLAB_LOGIC_LIBRARIES)
  add_subdirectory(src/${lib})
endforeach()
# Shipped data: build/share/cglab/{assets,scenes} link to the source tree, so the build tree and an
# installed prefix (PREFIX/bin/cglab, PREFIX/share/cglab/...) follow one rule: <exe>/../share/cglab
# (src/core/data_paths.h).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/cglab)
foreach(data_dir assets scenes)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data_dir} ${CMAKE_BINARY_DIR}/share/cglab/${data_dir} SYMBOLIC)
  install(DIRECTORY ${data_dir}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cglab/${data_dir})
endforeach()

add_subdirectory(src/gl)
add_subdirectory(src/labs)
if(EMSCRIPTEN)
  add_subdirectory(src/web)  # the page replaces app/main.cpp (docs/architecture.md)
else()
  add_subdirectory(src/app)
  add_subdirectory(bench)  # cglab-bench, which `cglab bench` runs; Google Benchmark programs with CGLAB_BENCH
endif()

if(CGLAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(CGLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
