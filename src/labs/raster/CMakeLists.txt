# labs/raster — Lab 1's front-end (Assignment 1): the GL-free model (model/: the frame buffer,
# clicks, step mode) and the view (glDrawPixels, overlay, panel).
cglab_library(raster_model SOURCES model/raster_model.cpp model/raster_student.cpp DEPS cglab::lab_model cglab::raster cglab::exercise)
cglab_lab_view(raster SOURCES raster_view.cpp raster_view_overlay.cpp raster_view_panel.cpp)
