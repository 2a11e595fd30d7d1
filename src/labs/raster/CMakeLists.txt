# labs/raster — Lab 1's front-end (Assignment 1): the GL-free model (model/: the frame buffer,
# clicks, step mode) and the view (glDrawPixels, overlay, panel).
cglab_library(raster_model SOURCES model/raster_model.cpp model/raster_student.cpp DEPS cglab::lab_model cglab::raster cglab::exercise)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raster_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raster_view.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/raster_view_overlay.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raster_view_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::raster_model)
