# labs/homework — the written homework in the launcher (issue 18 item 5): the GL-free model
# (model/: the solved homework, the step shown, the switches, the figure's view) and the view
# (glDrawPixels of the figure drawn by src/homework/, the questions and answers in the panel).
cglab_library(homework_model SOURCES model/homework_model.cpp DEPS cglab::lab_model cglab::homework cglab::raster)
target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/homework_view.cpp ${CMAKE_CURRENT_SOURCE_DIR}/homework_view_panel.cpp)
target_link_libraries(cglab_labs PUBLIC cglab::homework_model)
