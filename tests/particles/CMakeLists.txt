cglab_test(particles_tests
  SOURCES particle_step_test.cpp particle_system_test.cpp particle_files_test.cpp particles_command_test.cpp
          curve_animation_test.cpp
  DEPS cglab::particles)
# The lab through a headless GL context: its pictures, the splat layer against GL.
cglab_test(particles_lab_tests SOURCES particles_lab_test.cpp DEPS cglab::particles_view)
# The lab's model, GL-free (no EGL, no cglab::gl): its teaching views' numbers and the CLI twin.
cglab_test(particles_model_tests SOURCES particles_model_test.cpp particles_config_file_test.cpp DEPS cglab::particles_model)
add_dependencies(particles_model_tests cglab)
# The page's two-lane particle update (particle_step.cpp, compiled here a second time with it on
# natively, its functions renamed ..._by_two) against the library's step_range_passes, bit for bit.
cglab_test(particles_by_two_tests SOURCES particle_step_by_two_test.cpp ${PROJECT_SOURCE_DIR}/src/particles/particle_step.cpp
           DEPS cglab::particles)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/particles/particle_step.cpp TARGET_DIRECTORY particles_by_two_tests
                            PROPERTIES COMPILE_DEFINITIONS "CGLAB_PARTICLE_STEP_BY_TWO;step_range=step_range_by_two;step_range_passes=step_range_passes_by_two")
target_compile_options(particles_by_two_tests PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
