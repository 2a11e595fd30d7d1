# labs/particles — the particles-and-curves lab (Assignment 5): the GL-free model (model/) and the
# view that draws it.
cglab_library(particles_model
  SOURCES model/particles_model.cpp model/particles_controls.cpp model/particles_config_file.cpp model/particles_camera.cpp model/particle_colors.cpp
          model/particle_inspector.cpp model/particles_student.cpp
  DEPS cglab::lab_model cglab::particles cglab::curves cglab::exercise)
cglab_lab_view(particles
  SOURCES particles_view.cpp particles_view_particles.cpp particles_view_panel.cpp particles_view_explain.cpp
          segment_text.cpp
  DEPS cglab::splat)
