# raytrace — Assignment 4: scene files and NFF, BVH, Whitted ray tracing, threads. No GL.
cglab_library(raytrace
  SOURCES scene_parser.cpp nff_parser.cpp polygon_triangulation.cpp bvh.cpp wide_bvh.cpp accelerator.cpp packet_traversal.cpp camera.cpp tracer.cpp tracer_packet.cpp tracer_explain.cpp ray_explanation.cpp renderer.cpp user_ray.cpp
  DEPS cglab::core Threads::Threads)
# The window's progressive refinement (the raytrace lab's scheduler), on the renderer's public API.
target_sources(cglab_raytrace PRIVATE progressive_render.cpp)
# The wide BVH's box tests use AVX2 and FMA (8 lanes in one instruction) where the build
# machine has them: a compile-time choice, so such a binary needs such a CPU; -DCGLAB_AVX2=OFF (and
# any compiler or target without them, e.g. the browser build) compiles the portable loop instead.
if(NOT DEFINED CACHE{CGLAB_AVX2})
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        CGLAB_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
endif()
option(CGLAB_AVX2 "Build the ray tracer's box tests with AVX2 + FMA" ${CGLAB_HOST_HAS_AVX2})
if(CGLAB_AVX2)
  target_compile_options(cglab_raytrace PRIVATE -mavx2 -mfma)
endif()
# No contraction into fused multiply-adds outside the intrinsics: the primitive tests round the
# same with and without FMA hardware, so both builds find the same hits (GCC contracts by default).
target_compile_options(cglab_raytrace PRIVATE -ffp-contract=off)
