cglab_library(core
  SOURCES controls.cpp image.cpp json.cpp output_file.cpp standard_output.cpp temporary_files.cpp text_input.cpp
  DEPS PkgConfig::STB)
