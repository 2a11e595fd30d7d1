cglab_library(core
  SOURCES atomic_file.cpp controls.cpp error.cpp image.cpp input_file.cpp json.cpp text_input.cpp
  DEPS PkgConfig::STB)
