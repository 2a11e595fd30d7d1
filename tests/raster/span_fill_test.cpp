// The vectorised span loop against the plain formula round(first + i·step), for every span length
// around the block size and for gradients that leave [0, 255] by a hair at either end.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/math/vec.h"
#include "core/rng.h"
#include "raster/span_fill.h"

namespace cglab::raster {
namespace {

Levels levels(const Vec3d& c) { return Levels{float(c.x), float(c.y), float(c.z), 0.0f}; }

TEST(RasterSpan, MatchesTheRoundedLinearFormula) {
  Rng rng(7);
  for (int count = 1; count <= 200; ++count)
    for (int trial = 0; trial < 20; ++trial) {
      Vec3d first, last;
      for (std::size_t c = 0; c < 3; ++c) first[c] = rng.uniform(0, 255), last[c] = rng.uniform(0, 255);
      const Vec3d step = count > 1 ? (last - first) / double(count - 1) : Vec3d{};
      std::vector<std::uint8_t> out(std::size_t(count) * 3 + 3, 77);
      fill_span(out.data(), count, make_span_gradient(levels(first), levels(step)));
      for (int i = 0; i < count; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
          const double exact = first[c] + i * step[c];
          ASSERT_LE(std::abs(out[std::size_t(i) * 3 + c] - exact), 0.5 + 0.01) << count << " " << i;
        }
      EXPECT_EQ(out[std::size_t(count) * 3], 77) << "wrote past the span";
    }
}

// Every byte is exactly the fixed-point formula uint8(⌊(first + i·step) / 65536⌋) of span_fill.h —
// the vector loop, its last block that ends at the span's end, and the short spans alike — and
// nothing outside the span is written.
TEST(RasterSpan, EveryByteIsTheFixedPointFormula) {
  Rng rng(29);
  for (int count = 1; count <= 300; ++count)
    for (int trial = 0; trial < 10; ++trial) {
      Vec3d first, last;
      for (std::size_t c = 0; c < 3; ++c) first[c] = rng.uniform(-0.1, 255.1), last[c] = rng.uniform(-0.1, 255.1);
      const Vec3d step = count > 1 ? (last - first) / double(count - 1) : Vec3d{};
      const SpanGradient gradient = make_span_gradient(levels(first), levels(step));
      std::vector<std::uint8_t> out(std::size_t(count) * 3 + 6, 77);
      fill_span(out.data() + 3, count, gradient);
      for (int i = 0; i < count; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
          const std::int64_t fixed = std::int64_t(gradient.first[c]) + std::int64_t(i) * gradient.step[c];
          ASSERT_EQ(out[3 + std::size_t(i) * 3 + c], std::uint8_t(fixed >> 16)) << count << " " << i << " " << c;
        }
      for (std::size_t b :
           {std::size_t(0), std::size_t(1), std::size_t(2), out.size() - 3, out.size() - 2, out.size() - 1})
        ASSERT_EQ(out[b], 77) << "wrote outside the span of " << count;
    }
}

TEST(RasterSpan, RoundingHairsOutsideTheRangeDoNotWrapAround) {
  for (int count : {1, 2, 15, 16, 17, 1000, 16384}) {
    std::vector<std::uint8_t> out(std::size_t(count) * 3);
    // Red falls from 255 + 1e-4 to −1e-4, green rises the other way, blue stays at 255 + 1e-4:
    // what the edge walk's rounding can produce at worst (the precondition allows 1/8 level).
    const Vec3d first{255 + 1e-4, -1e-4, 255 + 1e-4};
    const Vec3d step = count > 1 ? Vec3d{-255 - 2e-4, 255 + 2e-4, 0} / double(count - 1) : Vec3d{};
    fill_span(out.data(), count, make_span_gradient(levels(first), levels(step)));
    EXPECT_EQ(out[0], 255);
    EXPECT_EQ(out[1], 0);
    for (int i = 0; i < count; ++i) ASSERT_EQ(out[std::size_t(i) * 3 + 2], 255);
    if (count > 1) {
      EXPECT_EQ(out[std::size_t(count - 1) * 3], 0);
      EXPECT_EQ(out[std::size_t(count - 1) * 3 + 1], 255);
    }
    for (int i = 1; i < count; ++i) {  // monotone: no wrap-around at either end
      ASSERT_LE(out[std::size_t(i) * 3], out[std::size_t(i - 1) * 3]);
      ASSERT_GE(out[std::size_t(i) * 3 + 1], out[std::size_t(i - 1) * 3 + 1]);
    }
  }
}

TEST(RasterSpan, LongSpansStayWithinAQuarterLevelOfRounding) {
  const int count = 16384;
  std::vector<std::uint8_t> out(std::size_t(count) * 3);
  const Vec3d first{0.2, 254.9, 100.0}, step{255.0 / count, -254.0 / count, 1.0 / 3.0 / count};
  fill_span(out.data(), count, make_span_gradient(levels(first), levels(step)));
  for (int i = 0; i < count; ++i)
    for (std::size_t c = 0; c < 3; ++c)
      ASSERT_LE(std::abs(out[std::size_t(i) * 3 + c] - (first[c] + i * step[c])), 0.75);
}

}  // namespace
}  // namespace cglab::raster
