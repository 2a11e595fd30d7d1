# raytrace — Assignment 4: scene files and NFF, BVH, Whitted ray tracing, threads. No GL.
cglab_library(raytrace
  SOURCES scene_parser.cpp nff_parser.cpp polygon_triangulation.cpp bvh.cpp wide_bvh.cpp accelerator.cpp camera.cpp tracer.cpp tracer_explain.cpp ray_explanation.cpp renderer.cpp
  DEPS cglab::core Threads::Threads)
# The window's progressive refinement (the raytrace lab's scheduler), on the renderer's public API.
target_sources(cglab_raytrace PRIVATE progressive_render.cpp)
