# labs/rotations — Lab 2's front-end: four helicopters, four rotation representations (Assignment 2).
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rotations_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rotations_lab_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::rotations cglab::helicopter)
