// The span loop (see span_fill.h).
#include "raster/span_fill.h"

#include <algorithm>
#include <cmath>

namespace cglab::raster {

namespace {

constexpr double kOne = 65536.0;  // 16.16 fixed point
// Biased values are kept in [kLowest, kHighest] so that truncating the step toward zero (which
// may lose up to one unit per pixel) can neither go below 0 nor reach 256.
constexpr double kLowest = 2.0 / kOne;
constexpr double kHighest = 256.0 - 2.0 / kOne;

// Pixels per vectorised iteration: 16 RGB pixels are 48 bytes, three full 16-byte stores.
constexpr int kBlock = 16;

}  // namespace

SpanGradient make_span_gradient(const Vec3d& first, const Vec3d& step, int count) {
  SpanGradient g{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double start = std::clamp(first[c] + 0.5, kLowest, kHighest);
    double delta = count > 1 ? step[c] : 0.0;
    if (count > 1) {
      const double end = start + (count - 1) * delta;
      // Rare: the walk's rounding took the far end a hair outside [0, 255]; aim at the clamped end.
      if (end < kLowest || end > kHighest) delta = (std::clamp(end, kLowest, kHighest) - start) / (count - 1);
    }
    // Truncation (not rounding) of both keeps every first + i·step between the two clamped ends.
    g.first[c] = static_cast<std::int32_t>(start * kOne);
    g.step[c] = static_cast<std::int32_t>(std::trunc(delta * kOne));
  }
  return g;
}

void fill_span(std::uint8_t* out, int count, const SpanGradient& gradient) {
  if (count < kBlock) {
    // Short spans (small triangles, triangle tips): a plain loop, no block set-up.
    std::int32_t r = gradient.first[0], g = gradient.first[1], b = gradient.first[2];
    for (int i = 0; i < count; ++i, out += 3) {
      out[0] = static_cast<std::uint8_t>(r >> 16);
      out[1] = static_cast<std::uint8_t>(g >> 16);
      out[2] = static_cast<std::uint8_t>(b >> 16);
      r += gradient.step[0];
      g += gradient.step[1];
      b += gradient.step[2];
    }
    return;
  }
  // Byte j of a block belongs to channel j % 3 of pixel j / 3: one accumulator per byte, all
  // advanced by kBlock steps per iteration — independent lanes the compiler packs into vectors.
  std::int32_t value[3 * kBlock], advance[3 * kBlock];
  for (int i = 0; i < kBlock; ++i)
    for (int c = 0; c < 3; ++c) {
      value[3 * i + c] = gradient.first[c] + i * gradient.step[c];
      advance[3 * i + c] = kBlock * gradient.step[c];
    }
  for (; count >= kBlock; count -= kBlock, out += 3 * kBlock)
    for (int j = 0; j < 3 * kBlock; ++j) {
      out[j] = static_cast<std::uint8_t>(value[j] >> 16);
      value[j] += advance[j];
    }
  for (int j = 0; j < 3 * count; ++j) out[j] = static_cast<std::uint8_t>(value[j] >> 16);
}

}  // namespace cglab::raster
