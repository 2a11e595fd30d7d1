# helicopter/ — the hand-made helicopter model (geometry + part hierarchy), shared by Labs 2 and 3. No GL.
cglab_library(helicopter
  SOURCES mesh.cpp surfaces.cpp helicopter_model.cpp
  DEPS cglab::core)
