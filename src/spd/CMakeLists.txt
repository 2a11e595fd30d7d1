# spd/ — Eric Haines' Standard Procedural Database generators, our own implementation (no GL).
cglab_library(spd
  SOURCES nff_writer.cpp generators.cpp scene_cache.cpp scene_catalog.cpp balls.cpp gears.cpp mount.cpp rings.cpp teapot.cpp tetra.cpp tree.cpp
  DEPS cglab::core)
