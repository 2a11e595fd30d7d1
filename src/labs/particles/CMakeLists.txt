# labs/particles — the particles-and-curves front-end (Assignment 5).
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab_panel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/segment_text.cpp ${CMAKE_CURRENT_SOURCE_DIR}/splat_layer.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::particles cglab::curves)
