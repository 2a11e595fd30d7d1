# labs/raytrace — Lab 4 (Assignment 4): RaytraceModel (model/, GL-free: scene, orbit, progressive
# render, pixel inspector) and RaytraceView (glDrawPixels of the image, overlays, panel).
cglab_library(raytrace_model
  SOURCES model/raytrace_model.cpp model/raytrace_image.cpp model/pixel_inspector.cpp
  DEPS cglab::lab_model cglab::raytrace cglab::spd)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_view_panel.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raytrace_inspector_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::raytrace_model)
