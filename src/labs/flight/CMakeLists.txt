# labs/flight — Lab 3 (Assignment 3): flight_model is the GL-free half (model/); the view draws
# flight::FlightScene with legacy GL.
cglab_library(flight_model SOURCES model/flight_model.cpp model/flight_student.cpp
  DEPS cglab::lab_model cglab::flight cglab::helicopter cglab::exercise)
cglab_lab_view(flight SOURCES flight_view.cpp flight_view_panel.cpp flight_stencil_view.cpp)
