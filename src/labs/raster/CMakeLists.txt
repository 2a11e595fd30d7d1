# labs/raster — Lab 1's front-end: the simulated frame buffer on glDrawPixels, clicks, overlay (Assignment 1).
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raster_lab.cpp ${CMAKE_CURRENT_SOURCE_DIR}/raster_lab_overlay.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/raster_lab_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::raster)
