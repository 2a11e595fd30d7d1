// The inner loop of the scan converter: one span of RGB8 pixels whose color grows by a constant
// step per pixel — the spec's "R is incremented by ΔR for each rightward move" (Assignment 1,
// "Coloring the triangle"), for R, G and B at once. The step is held in 16.16 fixed point, so the
// loop has no division, no float→int conversion and no bounds check, and the compiler vectorises
// it (16 pixels = 48 bytes per iteration).
#pragma once

#include <cstdint>

#include "core/math/vec.h"

namespace cglab::raster {

// A span's colors in 16.16 fixed-point levels, pre-biased by +0.5 so that dropping the fraction
// rounds to nearest. Every value first + i·step (0 ≤ i < count) lies in [0, 256·65536).
struct SpanGradient {
  std::int32_t first[3];
  std::int32_t step[3];
};

// The gradient whose pixel i has color `first + i·step` (levels, i = 0 … count−1), rounded to the
// nearest level. Values slightly outside [0, 255] — rounding in the edge walk — are clamped at the
// span's ends, so the loop needs no clamp; the result stays within 1/4 level of the exact values
// plus rounding for spans up to 16384 pixels.
SpanGradient make_span_gradient(const Vec3d& first, const Vec3d& step, int count);

// Writes `count` ≥ 1 pixels (3·count bytes) at `out`.
void fill_span(std::uint8_t* out, int count, const SpanGradient& gradient);

}  // namespace cglab::raster
