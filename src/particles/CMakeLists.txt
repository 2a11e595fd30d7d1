# particles/ — the particle simulation: emission, forces, obstacles, lifetimes, threads (no GL).
cglab_library(particles
  SOURCES particle_parameters.cpp particle_state.cpp emission.cpp particle_step.cpp particle_system.cpp
          thread_pool.cpp particle_config.cpp state_csv.cpp
  DEPS cglab::core Threads::Threads)
# sqrt without errno lets the compiler vectorise the update loops (the results are the same:
# sqrt of a negative number never happens there, and errno is not read).
target_compile_options(cglab_particles PRIVATE -fno-math-errno)
