# bench/ — Google Benchmark programs (built when CGLAB_BENCH is on and libbenchmark is found).
# math_bench: core/math's Mat4×Mat4, Mat4×Vec4 and quaternion×quaternion (issue 3).
add_executable(math_bench math_bench.cpp)
target_link_libraries(math_bench PRIVATE cglab::core benchmark::benchmark)
cglab_target_options(math_bench)
