cglab_library(core
  SOURCES atomic_file.cpp controls.cpp image.cpp json.cpp text_input.cpp
  DEPS PkgConfig::STB)
