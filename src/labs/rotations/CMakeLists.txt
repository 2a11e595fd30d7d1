# labs/rotations — Lab 2 (Assignment 2): four helicopters, four rotation representations.
# rotations_model is the GL-free half (model/); the view draws it with legacy GL.
cglab_library(rotations_model SOURCES model/rotations_model.cpp model/rotations_student.cpp DEPS cglab::lab_model cglab::rotations cglab::exercise)
cglab_lab_view(rotations SOURCES rotations_view.cpp rotations_view_panel.cpp DEPS cglab::helicopter)
