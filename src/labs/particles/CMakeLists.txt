# labs/particles — the particles-and-curves front-end (Assignment 5).
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab_panel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/segment_text.cpp ${CMAKE_CURRENT_SOURCE_DIR}/splat_layer.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::particles cglab::curves)
# Where the sample curve is found when CGLAB_ASSETS is not set: this source tree's assets/.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/particles_lab.cpp TARGET_DIRECTORY cglab_labs APPEND PROPERTY
  COMPILE_DEFINITIONS CGLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
