# homework/ — the written homework solved with core/math (no GL); `cglab homework` prints it, its
# questions, or draws it (the figure drawn with raster/'s scan converter).
cglab_library(homework SOURCES homework.cpp homework_figure.cpp homework_questions.cpp homework_report.cpp
  DEPS cglab::core cglab::raster)
