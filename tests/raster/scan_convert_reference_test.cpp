// The plain reference scan converter (src/raster/scan_convert_reference.h) against the fast one and
// against the exact oracle, on thousands of random triangles — inside, crossing the borders, off
// screen, far (up to the reference's ±10^4), slivers, collinear, coincident, horizontal:
//   * both set exactly the same pixels, and those are exactly the pixels whose centers lie in the
//     closed triangle (exact_coverage.h);
//   * their colors differ by at most one level per channel. Why they may differ at all: the fast
//     path interpolates in float and rounds through 16.16 fixed point (span_fill.h), the reference
//     in double, so a color within a few 2^−16 of a half level rounds up in one and down in the
//     other; the reference is within half a level (plus rounding noise) of the affine color.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "exact_coverage.h"
#include "raster/scan_convert.h"
#include "raster/scan_convert_reference.h"

namespace cglab::raster {
namespace {

using testing::edge_function;
using testing::inside_closed_triangle;

constexpr int kWidth = 48, kHeight = 40;

int coordinate(Rng& rng, int size) {
  const double kind = rng.uniform();
  if (kind < 0.6) return int(rng.integer(-8, size + 8));                       // in or near the frame buffer
  if (kind < 0.85) return int(rng.integer(-60, size + 60));                    // edges crossing the borders
  return int(rng.integer(-kReferenceMaxCoordinate, kReferenceMaxCoordinate));  // far off screen
}

Vec3d random_color(Rng& rng) {
  if (rng.uniform() < 0.5)
    return {double(rng.integer(0, 255)), double(rng.integer(0, 255)), double(rng.integer(0, 255))};
  return {255 * rng.uniform(), 255 * rng.uniform(), 255 * rng.uniform()};  // not whole levels
}

std::array<Vertex, 3> random_triangle(Rng& rng) {
  std::array<Vertex, 3> v;
  const bool unclipped = rng.uniform() < 0.25;
  for (Vertex& p : v)
    p = unclipped ? Vertex{int(rng.integer(0, kWidth - 1)), int(rng.integer(0, kHeight - 1)), random_color(rng)}
                  : Vertex{coordinate(rng, kWidth), coordinate(rng, kHeight), random_color(rng)};
  const double kind = rng.uniform();
  if (kind < 0.1) {  // collinear: v2 on the lattice line through v0 and v1, within range
    const int dx = v[1].x - v[0].x, dy = v[1].y - v[0].y, g = std::max(1, std::gcd(dx, dy));
    const int k = int(rng.integer(-3, 3));
    const int x = v[0].x + dx / g * k, y = v[0].y + dy / g * k;
    if (std::abs(x) <= kReferenceMaxCoordinate && std::abs(y) <= kReferenceMaxCoordinate) v[2].x = x, v[2].y = y;
  } else if (kind < 0.13) {
    v[1].x = v[0].x, v[1].y = v[0].y;  // two coincident vertices
  } else if (kind < 0.15) {
    v[1].x = v[2].x = v[0].x, v[1].y = v[2].y = v[0].y;  // one point
  } else if (kind < 0.22) {
    v[2].y = v[int(rng.integer(0, 1))].y;  // a horizontal edge
  } else if (kind < 0.25) {
    v[1].y = v[2].y = v[0].y;  // all on one scan line
  }
  return v;
}

// A drawing and which pixels it set: drawn twice, on black and on white, a pixel is set exactly
// when it differs from the background in either (no color is both).
struct Drawing {
  FrameBuffer on_black{kWidth, kHeight}, on_white{kWidth, kHeight};
  bool set(int x, int y) const {
    return on_black.pixel(x, y) != Rgb8{0, 0, 0} || on_white.pixel(x, y) != Rgb8{255, 255, 255};
  }
};

template <typename Draw> Drawing draw(const std::array<Vertex, 3>& v, Draw scan_convert) {
  Drawing d;
  d.on_white.clear({255, 255, 255});
  scan_convert(d.on_black, v[0], v[1], v[2]);
  scan_convert(d.on_white, v[0], v[1], v[2]);
  return d;
}

void fast(FrameBuffer& f, const Vertex& a, const Vertex& b, const Vertex& c) { scan_convert_triangle(f, a, b, c); }

TEST(ScanConvertReference, SetsTheSamePixelsAsTheFastPathAndTheExactOracle) {
  Rng rng(1212);
  int with_pixels = 0, degenerate = 0, clipped = 0, far = 0, one_level_apart = 0, pixels = 0;
  double worst_affine_error = 0;
  for (int n = 0; n < 5000; ++n) {
    const auto v = random_triangle(rng);
    const Drawing reference = draw(v, scan_convert_triangle_reference), fast_path = draw(v, fast);
    const bool has_area = edge_function(v[0], v[1], v[2].x, v[2].y) != 0;
    int covered = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const bool inside = inside_closed_triangle(v[0], v[1], v[2], x, y);
        ASSERT_EQ(reference.set(x, y), inside)
            << "triangle " << n << " (" << v[0].x << "," << v[0].y << ") (" << v[1].x << "," << v[1].y << ") ("
            << v[2].x << "," << v[2].y << ") pixel " << x << "," << y;
        ASSERT_EQ(fast_path.set(x, y), inside) << "triangle " << n << " pixel " << x << "," << y;
        if (!inside) continue;
        ++covered;
        const Rgb8 r = reference.on_black.pixel(x, y), f = fast_path.on_black.pixel(x, y);
        for (int c = 0; c < 3; ++c) {
          ASSERT_LE(std::abs(int(r[c]) - int(f[c])), 1)
              << "triangle " << n << " pixel " << x << "," << y << " channel " << c;
          one_level_apart += r[c] != f[c];
          if (has_area) {
            const double error = std::abs(r[c] - testing::affine_color(v[0], v[1], v[2], c, x, y));
            worst_affine_error = std::max(worst_affine_error, error);
            ASSERT_LE(error, 0.5 + 1e-6) << "triangle " << n << " pixel " << x << "," << y << " channel " << c;
          }
        }
      }
    pixels += covered;
    if (covered == 0) continue;
    ++with_pixels;
    degenerate += !has_area;
    clipped += std::any_of(v.begin(), v.end(),
                           [](const Vertex& p) { return p.x < 0 || p.y < 0 || p.x >= kWidth || p.y >= kHeight; });
    far +=
        std::any_of(v.begin(), v.end(), [](const Vertex& p) { return std::abs(p.x) > 1000 || std::abs(p.y) > 1000; });
  }
  // The mix exercised what it is meant to, and the two agree almost everywhere to the level.
  EXPECT_GT(with_pixels, 3000);
  EXPECT_GT(degenerate, 100);
  EXPECT_GT(clipped, 1000);
  EXPECT_GT(with_pixels - clipped, 500);
  EXPECT_GT(far, 500);
  EXPECT_LT(one_level_apart, pixels * 3 / 1000) << one_level_apart << " of " << pixels * 3 << " channels";
  std::printf(
      "%d triangles with pixels (%d zero-area, %d clipped, %d far), %d pixels; %d channels one level apart; "
      "reference vs affine color: worst %.4f levels\n",
      with_pixels, degenerate, clipped, far, pixels, one_level_apart, worst_affine_error);
}

// The spec's worked quantities on one triangle: L02 from (0,0) to (2,4) on the left, L01 to (4,2)
// and L12 on the right; red 0 at vertex 0, 200 at vertex 1, 100 at vertex 2. On scan line 1,
// xL = 0.5 and xR = 2, R_L = 25 (a quarter of the way up L02), R_R = 100 (half way up L01), so
// ΔR = 75/1.5 = 50: pixels ⌈0.5⌉ = 1 … ⌊2⌋ = 2 get R_L + (1 − 0.5)·50 = 50, then 50 + ΔR = 100.
TEST(ScanConvertReference, FollowsTheSpecsFormulasOnOneTriangle) {
  FrameBuffer frame(6, 5);
  scan_convert_triangle_reference(frame, {0, 0, {0, 0, 0}}, {4, 2, {200, 0, 0}}, {2, 4, {100, 0, 0}});
  EXPECT_EQ(frame.pixel(0, 1)[0], 0);
  EXPECT_EQ(frame.pixel(1, 1)[0], 50);
  EXPECT_EQ(frame.pixel(2, 1)[0], 100);
  EXPECT_EQ(frame.pixel(3, 1)[0], 0);
}

TEST(ScanConvertReference, RefusesCoordinatesBeyondItsRange) {
  FrameBuffer frame(4, 4);
  EXPECT_THROW(scan_convert_triangle_reference(frame, {0, 0, {}}, {kReferenceMaxCoordinate + 1, 0, {}}, {0, 1, {}}),
               Error);
  EXPECT_NO_THROW(scan_convert_triangle_reference(frame, {0, 0, {}}, {kReferenceMaxCoordinate, 0, {}}, {0, 1, {}}));
}

}  // namespace
}  // namespace cglab::raster
