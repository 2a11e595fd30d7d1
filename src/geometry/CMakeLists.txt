# geometry/ — plain triangle meshes, materials and our analytic surface generators (Assignment 3
# Part II): the data the helicopter model is built from and gl/ uploads. No GL.
cglab_library(geometry
  SOURCES mesh.cpp surfaces.cpp
  DEPS cglab::core)
