# bench/ — the benchmarks: cglab-bench, the program `cglab bench` runs (its workloads are one file
# each, bench_<workload>.cpp, listed in bench_command.cpp), and the Google Benchmark programs
# (built when CGLAB_BENCH is on).
#
# cglab-bench shares cglab's main.cpp, argument parser, lab registry and sessions
# (cglab_app_shared); the shipped cglab links no benchmark peer, and `cglab bench` runs this
# sibling program (src/app/commands/benchmark_launcher.cpp). Its headers are included as
# "bench/..." from an include folder of its own.
file(GLOB CGLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(cglab-bench ${CGLAB_BENCH_SOURCES} ${PROJECT_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(cglab-bench PRIVATE cglab_app_shared cglab::spd)
set(bench_include ${CMAKE_BINARY_DIR}/include/cglab-bench)
file(REMOVE_RECURSE ${bench_include})
file(MAKE_DIRECTORY ${bench_include})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${bench_include}/bench SYMBOLIC)
target_include_directories(cglab-bench PRIVATE ${bench_include})
target_compile_definitions(cglab-bench PRIVATE CGLAB_VERSION="${PROJECT_VERSION}")
cglab_target_options(cglab-bench)
# Embree 3 is a benchmark peer of `cglab bench raytrace` only; the renderer never links it.
find_package(embree 3 QUIET)
if(TARGET embree)
  target_link_libraries(cglab-bench PRIVATE embree)
  target_compile_definitions(cglab-bench PRIVATE CGLAB_HAVE_EMBREE=1)
endif()
# Building cglab builds its benchmarks too, so `cglab bench` works in every build tree (and the
# tests that run it need nothing more); installing them is opt-in: --component bench.
add_dependencies(cglab cglab-bench)
install(TARGETS cglab-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bench EXCLUDE_FROM_ALL)

if(CGLAB_BENCH)
  find_package(benchmark REQUIRED)
  # math_bench: core/math's Mat4×Mat4, Mat4×Vec4 and quaternion×quaternion.
  add_executable(math_bench math_bench.cpp)
  target_link_libraries(math_bench PRIVATE cglab::core benchmark::benchmark)
  cglab_target_options(math_bench)
endif()
