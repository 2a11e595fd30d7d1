// Robustness sweep of the scan converter: 10^5 random triangles with vertices anywhere
// within ±10^6 — most of them far larger than the frame buffer or entirely outside it, some
// slivers and zero-area ones — drawn one after another into one small frame buffer. It must never
// write outside the buffer (ASan checks every store in the sanitizer build) and every triangle
// must set exactly the pixels its closed area covers: each is drawn in one flat color different
// from everything before it, and sample pixels are checked against the exact integer reference
// of tests/raster/exact_coverage.h — covered ones take the color, the others keep theirs.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>

#include "core/error.h"
#include "core/rng.h"
#include "raster/exact_coverage.h"
#include "raster/scan_convert.h"

namespace cglab::raster {
namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr int kTriangles = 100000;
constexpr int kSamplesPerTriangle = 12;

int coordinate(Rng& rng, int size) {
  const double kind = rng.uniform();
  if (kind < 0.5) return static_cast<int>(rng.integer(-1000000, 1000000));
  if (kind < 0.75) return static_cast<int>(rng.integer(-1000, 1000));
  return static_cast<int>(rng.integer(-4, size + 4));
}

Vertex random_vertex(Rng& rng) { return {coordinate(rng, kWidth), coordinate(rng, kHeight), {}}; }

TEST(RobustnessRaster, HundredThousandHugeRandomTrianglesCoverExactlyTheirPixels) {
  Rng rng(20261213);
  FrameBuffer frame(kWidth, kHeight);
  long long inside_samples = 0, outside_samples = 0;
  for (int t = 0; t < kTriangles; ++t) {
    Vertex v[3] = {random_vertex(rng), random_vertex(rng), random_vertex(rng)};
    if (t % 50 == 0) v[2] = {v[0].x + (v[1].x - v[0].x) / 2, v[0].y + (v[1].y - v[0].y) / 2, {}};  // collinear
    if (t % 97 == 0) v[1] = v[0];                                                                  // coincident
    // A flat color whose green differs from the previous triangle's by 100 levels: a pixel
    // this triangle set is told apart from one it left alone, within rounding.
    const Vec3d color{static_cast<double>(t % 256), static_cast<double>(t % 2 ? 200 : 100),
                      static_cast<double>((t * 7) % 256)};
    for (Vertex& x : v) x.color = color;
    std::array<std::array<int, 2>, kSamplesPerTriangle> at{};
    std::array<Rgb8, kSamplesPerTriangle> before{};
    for (int s = 0; s < kSamplesPerTriangle; ++s) {
      at[s] = {static_cast<int>(rng.integer(0, kWidth - 1)), static_cast<int>(rng.integer(0, kHeight - 1))};
      before[s] = frame.pixel(at[s][0], at[s][1]);
    }
    scan_convert_triangle(frame, v[0], v[1], v[2]);
    for (int s = 0; s < kSamplesPerTriangle; ++s) {
      const auto [x, y] = at[s];
      const Rgb8 after = frame.pixel(x, y);
      if (testing::inside_closed_triangle(v[0], v[1], v[2], x, y)) {
        ++inside_samples;
        for (int c = 0; c < 3; ++c)
          ASSERT_LE(std::abs(after[c] - static_cast<int>(color[c])), 1)
              << "triangle " << t << " (" << v[0].x << "," << v[0].y << ") (" << v[1].x << "," << v[1].y << ") ("
              << v[2].x << "," << v[2].y << ") pixel " << x << "," << y;
      } else {
        ++outside_samples;
        ASSERT_EQ(after, before[s]) << "triangle " << t << " (" << v[0].x << "," << v[0].y << ") (" << v[1].x << ","
                                    << v[1].y << ") (" << v[2].x << "," << v[2].y << ") set pixel " << x << "," << y
                                    << " outside it";
      }
    }
  }
  // Both outcomes were exercised often (the sweep is not all misses or all full-screen hits).
  EXPECT_GT(inside_samples, kTriangles);
  EXPECT_GT(outside_samples, kTriangles);
}

TEST(RobustnessRaster, RefusesCoordinatesBeyondItsLimitInsteadOfOverflowing) {
  FrameBuffer frame(8, 8);
  const Vertex a{0, 0, {255, 255, 255}}, b{kMaxCoordinate + 1, 0, {255, 255, 255}}, c{0, 5, {255, 255, 255}};
  EXPECT_THROW(scan_convert_triangle(frame, a, b, c), Error);
  const Vertex far{-kMaxCoordinate, kMaxCoordinate, {255, 0, 0}}, near{kMaxCoordinate, -kMaxCoordinate, {0, 255, 0}};
  scan_convert_triangle(frame, far, near, {kMaxCoordinate, kMaxCoordinate, {0, 0, 255}});  // at the limit: drawn
  EXPECT_NE(frame.pixel(7, 7), (Rgb8{0, 0, 0}));
}

}  // namespace
}  // namespace cglab::raster
