# helicopter/ — the hand-made helicopter model (part hierarchy built from geometry/'s surfaces), shared by Labs 2 and 3. No GL.
cglab_library(helicopter
  SOURCES helicopter_model.cpp
  DEPS cglab::core cglab::geometry)
