# Robustness sweeps (docs/hardening.md): extreme and degenerate input through the raster,
# particle and ray-casting libraries. Each sweep is built only once its library exists.
if(TARGET cglab::raster)
  cglab_test(robustness_raster_tests SOURCES raster_sweep_test.cpp DEPS cglab::raster)
endif()
if(TARGET cglab::particles)
  cglab_test(robustness_particles_tests SOURCES particle_sweep_test.cpp DEPS cglab::particles)
endif()
if(TARGET cglab::raytrace)
  cglab_test(robustness_raytrace_tests SOURCES raytrace_sweep_test.cpp DEPS cglab::raytrace)
endif()
if(TARGET cglab::raytrace AND TARGET cglab::particles AND TARGET cglab::curves)
  cglab_test(robustness_cli_tests SOURCES bad_input_cli_test.cpp hostile_input_cli_test.cpp output_cli_test.cpp)
  add_dependencies(robustness_cli_tests cglab)
endif()
cglab_test(robustness_core_tests SOURCES image_limits_test.cpp controls_round_trip_test.cpp DEPS cglab::core)
if(TARGET cglab::raytrace AND TARGET cglab::particles AND TARGET cglab::curves)
  cglab_test(robustness_inputs_tests SOURCES input_limits_test.cpp DEPS cglab::raytrace cglab::particles cglab::curves)
endif()
# The second hardening round: window.conf, signals around a commit, the memory budget, progress,
# escaping (own_files_test.cpp, app/window_settings.cpp compiled in), and the same through the
# real binary (own_files_and_budget_cli_test.cpp).
cglab_test(robustness_own_files_tests SOURCES own_files_test.cpp ${PROJECT_SOURCE_DIR}/src/app/window_settings.cpp
           DEPS cglab::core)
target_include_directories(robustness_own_files_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(TARGET cglab::raytrace AND TARGET cglab::particles AND TARGET cglab::curves)
  cglab_test(robustness_own_files_cli_tests SOURCES own_files_and_budget_cli_test.cpp)
  add_dependencies(robustness_own_files_cli_tests cglab)
endif()
