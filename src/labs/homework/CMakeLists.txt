# labs/homework — the written homework in the launcher: the GL-free model (model/: the solved
# homework, the step shown, the switches, the figure's view) and the view (glDrawPixels of the
# figure drawn by src/homework/, the questions and answers in the panel).
cglab_library(homework_model SOURCES model/homework_model.cpp DEPS cglab::lab_model cglab::homework cglab::raster)
cglab_lab_view(homework SOURCES homework_view.cpp homework_view_panel.cpp)
