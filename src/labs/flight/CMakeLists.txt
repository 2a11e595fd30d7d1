# labs/flight — Lab 3's front-end (Assignment 3): draws flight::FlightScene with legacy GL.
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/flight_lab.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::flight cglab::helicopter)
