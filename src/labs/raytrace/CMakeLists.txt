# labs/raytrace — Lab 4 (Assignment 4): RaytraceModel (model/, GL-free: scene, orbit, progressive
# render, pixel inspector) and RaytraceView (glDrawPixels of the image, overlays, panel).
cglab_library(raytrace_model
  SOURCES model/raytrace_model.cpp model/raytrace_image.cpp model/pixel_inspector.cpp model/raytrace_student.cpp
  DEPS cglab::lab_model cglab::raytrace cglab::spd cglab::exercise)
cglab_lab_view(raytrace SOURCES raytrace_view.cpp raytrace_view_panel.cpp raytrace_inspector_panel.cpp)
