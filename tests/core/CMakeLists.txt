# core/math tests. Eigen and GLM are independent oracles, used here only (never in src/).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
cglab_test(core_math_tests
  SOURCES linear_algebra_test.cpp quaternion_test.cpp rotation_conversions_test.cpp rotation_repair_test.cpp
  DEPS cglab::core Eigen3::Eigen glm::glm)
# The spine's own tests (controls, strict input, image I/O, atomic writes, RNG, thread pool).
cglab_test(core_spine_tests
  SOURCES controls_test.cpp data_paths_test.cpp orbit_test.cpp profiler_test.cpp output_file_test.cpp suggest_test.cpp text_input_test.cpp image_test.cpp rng_test.cpp thread_pool_test.cpp counted_test.cpp
  DEPS cglab::core)
