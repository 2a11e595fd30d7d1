# labs/flight — Lab 3's front-end (Assignment 3): draws flight::FlightScene with legacy GL.
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/flight_lab.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::flight cglab::helicopter)
# Where the textures are found when CGLAB_ASSETS is not set: this source tree's assets/.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/flight_lab.cpp TARGET_DIRECTORY cglab_labs APPEND PROPERTY
  COMPILE_DEFINITIONS CGLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
