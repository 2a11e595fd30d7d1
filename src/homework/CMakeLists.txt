# homework/ — the written homework solved with core/math (no GL); `cglab homework` prints it.
cglab_library(homework SOURCES homework.cpp homework_report.cpp DEPS cglab::core)
