# labs/raytrace — Lab 4's front-end: the ray-traced image on glDrawPixels, progressive (Assignment 4).
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_lab_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::raytrace cglab::spd)
