# labs/flight — Lab 3 (Assignment 3): flight_model is the GL-free half (model/); the view draws
# flight::FlightScene with legacy GL.
cglab_library(flight_model SOURCES model/flight_model.cpp model/flight_student.cpp
  DEPS cglab::lab_model cglab::flight cglab::helicopter cglab::exercise)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/flight_view.cpp ${CMAKE_CURRENT_SOURCE_DIR}/flight_view_panel.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/flight_stencil_view.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::flight_model)
