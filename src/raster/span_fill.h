// The inner loop of the scan converter: one span of RGB8 pixels whose color grows by a constant
// step per pixel — the spec's "R is incremented by ΔR for each rightward move" (Assignment 1,
// "Coloring the triangle"), for R, G and B at once. The step is held in 16.16 fixed point, so the
// loop has no division, no float→int conversion and no bounds check. Spans of 16 pixels and more
// are written by vector code (span_fill.cpp): on x86-64 SSE2 intrinsics, 16 pixels = 48 bytes per
// iteration, and AVX2 where the CPU has it, 32 pixels = 96 bytes, at about the store bandwidth;
// elsewhere (the browser) a loop the compiler vectorises. All give the same bytes.
#pragma once

#include <cstdint>

namespace cglab::raster {

// R, G, B (and an unused lane) in one SSE register: the per-scan-line color arithmetic is one
// instruction for all three channels. GCC and clang vector extensions, lowered to scalar code
// where a target has no vectors.
using Levels = float __attribute__((vector_size(16)));
using FixedLevels = std::int32_t __attribute__((vector_size(16)));

// A span's colors in 16.16 fixed-point levels, pre-biased by +0.5 so that dropping the fraction
// rounds to nearest. Every value first + i·step (0 ≤ i < count) lies in [0, 256·65536).
struct SpanGradient {
  FixedLevels first;
  FixedLevels step;
};

// The gradient whose pixel i has color `first + i·step` (levels, i = 0 … count−1), rounded to the
// nearest level. Precondition: those values lie in [−1/8, 255 + 1/8], count ≤ 16384, and step is
// 0 when count is 1 — the scan converter's values are convex combinations of vertex colors in
// [0, 255], off by rounding only. Then the fixed-point values (+0.5 bias, start and step
// truncated, at most one unit lost per pixel, so at most 1/4 level over 16384 pixels) stay within
// [0, 256) and no clamp is needed.
inline SpanGradient make_span_gradient(Levels first, Levels step);

// The same in two steps, for a caller that interpolates colors already in fixed-point units:
// to_span_units(c) = c·65536 + 32768 (the rounding bias carries through any interpolation whose
// weights sum to 1), and span_gradient_from_units(first units, step units) = two conversions.
// Scaling by a power of two costs floats no precision; the bias costs them one bit.
inline Levels to_span_units(Levels levels);
inline SpanGradient span_gradient_from_units(Levels first, Levels step);

// Writes `count` ≥ 1 pixels (3·count bytes) at `out`.
inline void fill_span(std::uint8_t* out, int count, const SpanGradient& gradient);

// Both are inline (below): small triangles have spans of a pixel or three, where a call and the
// block set-up would cost more than the pixels.

namespace span_detail {

constexpr float kOne = 65536.0f;  // 16.16 fixed point
// Pixels per vectorised iteration: 16 RGB pixels are 48 bytes, three full 16-byte stores.
constexpr int kBlock = 16;

// The vectorised loop for spans of at least kBlock pixels (span_fill.cpp).
void fill_long_span(std::uint8_t* out, int count, const SpanGradient& gradient);

}  // namespace span_detail

inline Levels to_span_units(Levels levels) {
  using span_detail::kOne;
  return levels * kOne + 0.5f * kOne;
}

inline SpanGradient span_gradient_from_units(Levels first, Levels step) {
  return {__builtin_convertvector(first, FixedLevels), __builtin_convertvector(step, FixedLevels)};
}

inline SpanGradient make_span_gradient(Levels first, Levels step) {
  return span_gradient_from_units(to_span_units(first), step * span_detail::kOne);
}

inline void fill_span(std::uint8_t* out, int count, const SpanGradient& gradient) {
  if (count >= span_detail::kBlock) {
    span_detail::fill_long_span(out, count, gradient);
    return;
  }
  std::int32_t r = gradient.first[0], g = gradient.first[1], b = gradient.first[2];
  for (int i = 0; i < count; ++i, out += 3) {
    out[0] = static_cast<std::uint8_t>(r >> 16);
    out[1] = static_cast<std::uint8_t>(g >> 16);
    out[2] = static_cast<std::uint8_t>(b >> 16);
    r += gradient.step[0];
    g += gradient.step[1];
    b += gradient.step[2];
  }
}

}  // namespace cglab::raster
