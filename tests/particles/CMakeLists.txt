cglab_test(particles_tests
  SOURCES particle_step_test.cpp particle_system_test.cpp particle_files_test.cpp particles_command_test.cpp
          curve_animation_test.cpp
  DEPS cglab::particles)
# The lab through a headless GL context: its pictures, the splat layer against GL.
cglab_test(particles_lab_tests SOURCES particles_lab_test.cpp DEPS cglab::particles_view)
# The lab's model, GL-free (no EGL, no cglab::gl): its teaching views' numbers and the CLI twin.
cglab_test(particles_model_tests SOURCES particles_model_test.cpp particles_config_file_test.cpp DEPS cglab::particles_model)
add_dependencies(particles_model_tests cglab)
