# labs/rotations — Lab 2 (Assignment 2): four helicopters, four rotation representations.
# rotations_model is the GL-free half (model/); the view draws it with legacy GL.
cglab_library(rotations_model SOURCES model/rotations_model.cpp model/rotations_student.cpp DEPS cglab::lab_model cglab::rotations cglab::exercise)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rotations_view.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rotations_view_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::rotations_model cglab::helicopter)
