# curves/ — closed Bézier curves from value sets: monomial form and forward differences (no GL).
cglab_library(curves
  SOURCES curve_file.cpp bezier_curve.cpp forward_differences.cpp curve_walker.cpp bezier_construction.cpp
  DEPS cglab::core)
