cglab_test(core_spine_tests
  SOURCES controls_test.cpp text_input_test.cpp image_test.cpp rng_test.cpp
  DEPS cglab::core)
