cglab_library(core
  SOURCES controls.cpp data_paths.cpp profiler.cpp error.cpp image.cpp input_file.cpp json.cpp output_file.cpp standard_output.cpp suggest.cpp temporary_files.cpp text_input.cpp thread_pool.cpp user_folders.cpp private_folder.cpp memory_budget.cpp progress.cpp counted.cpp
  DEPS PkgConfig::STB Threads::Threads)
# The data search rule (data_paths.cpp) knows the install prefix and this source tree as fallbacks.
include(GNUInstallDirs)
set_property(SOURCE data_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  CGLAB_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/cglab" CGLAB_DATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGLAB_VERSION="${PROJECT_VERSION}")
