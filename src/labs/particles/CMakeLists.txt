# labs/particles — the particles-and-curves lab (Assignment 5): the GL-free model (model/) and the
# view that draws it.
cglab_library(particles_model
  SOURCES model/particles_model.cpp model/particles_controls.cpp model/particles_config_file.cpp model/particles_camera.cpp model/particle_colors.cpp
          model/particle_inspector.cpp model/particles_student.cpp
  DEPS cglab::lab_model cglab::particles cglab::curves cglab::exercise)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/particles_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/particles_view_particles.cpp ${CMAKE_CURRENT_SOURCE_DIR}/particles_view_panel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/particles_view_explain.cpp ${CMAKE_CURRENT_SOURCE_DIR}/segment_text.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::particles_model cglab::splat)
