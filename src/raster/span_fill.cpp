// The vectorised span loop (see span_fill.h).
#include "raster/span_fill.h"

namespace cglab::raster::span_detail {

void fill_long_span(std::uint8_t* out, int count, const SpanGradient& gradient) {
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

}  // namespace cglab::raster::span_detail
