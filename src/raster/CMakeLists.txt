# raster/ — Assignment 1: the simulated frame buffer and triangle scan conversion (no GL).
cglab_library(raster
  SOURCES canvas.cpp frame_buffer.cpp scan_convert.cpp scan_convert_reference.cpp scan_steps.cpp scan_trace.cpp sketch.cpp span_fill.cpp
  DEPS cglab::core)
