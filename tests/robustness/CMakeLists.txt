# Robustness sweeps (issue 9, docs/hardening.md): extreme and degenerate input through the raster,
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
