# particles/ — the particle simulation: emission, forces, obstacles, lifetimes, threads (no GL).
cglab_library(particles
  SOURCES particle_parameters.cpp particle_state.cpp emission.cpp particle_step.cpp particle_system.cpp
          particle_config.cpp state_csv.cpp curve_animation.cpp
  DEPS cglab::core Threads::Threads)
# These let the compiler vectorise the update loops without changing a single result: sqrt
# without errno (errno is never read), and no floating-point traps assumed (none are enabled), so a
# division whose result a select then discards may be computed for every lane. No reassociation,
# and no contraction into fused multiply-adds (GCC contracts by default in C++, and a clone built
# for a target with FMA would then round differently from the others).
target_compile_options(cglab_particles PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
# The plain one-particle step the fast one is tested against, built with the same flags.
target_sources(cglab_particles PRIVATE particle_step_reference.cpp)
