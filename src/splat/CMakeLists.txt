# splat/ — the CPU splat rasteriser the particles lab draws large particle counts with (no GL):
# particles projected, depth-tested against GL's depth read back, and added into an RGBA layer.
cglab_library(splat SOURCES splat_layer.cpp DEPS cglab::core cglab::particles)
