// Thousands of random triangles — near, far outside (up to ±10^6), slivers, collinear and
// coincident — drawn by the scan converter and checked pixel by pixel against the independent
// exact references of exact_coverage.h: coverage must match the closed-triangle rule exactly
// (the scan converter's DDA is exact, so not even the 1e-3 slack the assignment allows is needed),
// and colors must lie within one level of the affine interpolation of the vertex colors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/error.h"
#include "core/rng.h"
#include "exact_coverage.h"
#include "raster/scan_convert.h"

namespace cglab::raster {
namespace {

using testing::edge_function;
using testing::inside_closed_triangle;

constexpr int kWidth = 48, kHeight = 40;

struct Triangle {
  Vertex v[3];
};

int coordinate(Rng& rng, int size) {
  const double kind = rng.uniform();
  if (kind < 0.6) return int(rng.integer(-8, size + 8));       // in or near the frame buffer
  if (kind < 0.8) return int(rng.integer(-1000000, 1000000));  // far away
  return int(rng.integer(-60, size + 60));                     // edges crossing the borders
}

// G in 128 … 255 for every vertex makes every covered pixel non-black, so coverage can be read
// back; R and B are free.
Vec3d random_color(Rng& rng) {
  return {double(rng.integer(0, 255)), double(rng.integer(128, 255)), double(rng.integer(0, 255))};
}

Triangle random_triangle(Rng& rng) {
  Triangle t;
  for (Vertex& v : t.v) v = {coordinate(rng, kWidth), coordinate(rng, kHeight), random_color(rng)};
  const double kind = rng.uniform();
  if (kind < 0.1) {  // collinear: v2 = v0 + k·(v1 − v0)/g on the lattice line through v0 and v1
    const int dx = t.v[1].x - t.v[0].x, dy = t.v[1].y - t.v[0].y;
    const int g = std::max(1, std::gcd(dx, dy));
    const int k = int(rng.integer(-3 * g, 3 * g));
    const long long x = t.v[0].x + (long long)(dx / g) * k, y = t.v[0].y + (long long)(dy / g) * k;
    if (std::llabs(x) <= kMaxCoordinate && std::llabs(y) <= kMaxCoordinate) t.v[2] = {int(x), int(y), t.v[2].color};
  } else if (kind < 0.13) {
    t.v[1].x = t.v[0].x, t.v[1].y = t.v[0].y;  // two coincident vertices
  } else if (kind < 0.2) {
    t.v[2].y = t.v[int(rng.integer(0, 1))].y;  // a horizontal edge
  }
  return t;
}

std::int64_t twice_area(const Triangle& t) { return edge_function(t.v[0], t.v[1], t.v[2].x, t.v[2].y); }

TEST(RasterRandom, CoverageIsExactlyTheClosedTriangleAndColorsAreAffine) {
  Rng rng(20061212);
  int triangles_with_pixels = 0, degenerate = 0, far = 0;
  double worst_color_error = 0;
  for (int n = 0; n < 3000; ++n) {
    const Triangle t = random_triangle(rng);
    FrameBuffer frame(kWidth, kHeight);
    scan_convert_triangle(frame, t.v[0], t.v[1], t.v[2]);
    const bool has_area = twice_area(t) != 0;
    int covered = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Rgb8 p = frame.pixel(x, y);
        const bool drawn = p[1] != 0;
        ASSERT_EQ(drawn, inside_closed_triangle(t.v[0], t.v[1], t.v[2], x, y))
            << "triangle " << n << " (" << t.v[0].x << "," << t.v[0].y << ") (" << t.v[1].x << "," << t.v[1].y << ") ("
            << t.v[2].x << "," << t.v[2].y << ") pixel " << x << "," << y;
        if (!drawn) continue;
        ++covered;
        if (!has_area) continue;
        for (int c = 0; c < 3; ++c) {
          const double error = std::abs(p[c] - testing::affine_color(t.v[0], t.v[1], t.v[2], c, x, y));
          worst_color_error = std::max(worst_color_error, error);
          ASSERT_LE(error, 1.0) << "triangle " << n << " pixel " << x << "," << y << " channel " << c;
        }
      }
    if (covered > 0) ++triangles_with_pixels;
    if (covered > 0 && !has_area) ++degenerate;
    bool is_far = false;
    for (const Vertex& v : t.v) is_far = is_far || std::abs(v.x) > 100000 || std::abs(v.y) > 100000;
    if (covered > 0 && is_far) ++far;
  }
  // The mix really exercised what it is meant to.
  EXPECT_GT(triangles_with_pixels, 1500);
  EXPECT_GT(degenerate, 30);
  EXPECT_GT(far, 300);
  EXPECT_LE(worst_color_error, 0.75);  // rounding (0.5) plus a small margin: far inside one level
}

// Zero-area triangles have no affine color; the scan converter interpolates along the segment
// through the middle vertex (y order, x order when horizontal) — checked here from positions alone.
TEST(RasterRandom, CollinearTrianglesInterpolateAlongTheSegment) {
  Rng rng(415);
  int pixels = 0;
  for (int n = 0; n < 500; ++n) {
    const int dx = int(rng.integer(-4, 4)), dy = n % 5 == 0 ? 0 : int(rng.integer(0, 4));
    if (dx == 0 && dy == 0) continue;
    const int x0 = int(rng.integer(0, kWidth - 1)), y0 = int(rng.integer(0, kHeight - 1));
    int k[3] = {0, int(rng.integer(1, 12)), int(rng.integer(-12, -1))};  // distinct, middle one at k = 0
    Vertex v[3];
    for (int i = 0; i < 3; ++i) v[i] = {x0 + k[i] * dx, y0 + k[i] * dy, random_color(rng)};
    FrameBuffer frame(kWidth, kHeight);
    const int shuffle = int(rng.integer(0, 2));
    scan_convert_triangle(frame, v[shuffle], v[(shuffle + 1) % 3], v[(shuffle + 2) % 3]);
    for (int j = -12; j <= 12; ++j) {
      const int x = x0 + j * dx, y = y0 + j * dy;
      if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) continue;
      const Rgb8 p = frame.pixel(x, y);
      if (j > k[1] || j < k[2]) {
        EXPECT_EQ(p[1], 0) << "beyond the segment";
        continue;
      }
      // Linear between the middle vertex (k = 0) and the end on this side.
      const Vertex& end = j >= 0 ? v[1] : v[2];
      const double s = j == 0 ? 0.0 : double(j) / (j >= 0 ? k[1] : k[2]);
      for (int c = 0; c < 3; ++c) ASSERT_LE(std::abs(p[c] - ((1 - s) * v[0].color[c] + s * end.color[c])), 1.0) << n;
      ++pixels;
    }
  }
  EXPECT_GT(pixels, 2000);
}

// What the inclusive rule ⌈xL⌉ … ⌊xR⌋ does on an edge shared by two triangles: a pixel whose
// center lies exactly on the shared edge is set by both (so the triangle drawn later decides its
// color), every other pixel by at most one, and nothing between them is left out.
TEST(RasterRandom, SharedEdgePixelsAreDrawnByBothTriangles) {
  Rng rng(2006);
  int on_edge = 0;
  for (int n = 0; n < 400; ++n) {
    Vertex a{int(rng.integer(-10, kWidth + 10)), int(rng.integer(-10, kHeight + 10)), {255, 255, 0}};
    Vertex b{int(rng.integer(-10, kWidth + 10)), int(rng.integer(-10, kHeight + 10)), {255, 255, 0}};
    Vertex c{int(rng.integer(-10, kWidth + 10)), int(rng.integer(-10, kHeight + 10)), {255, 255, 0}};
    Vertex d{int(rng.integer(-10, kWidth + 10)), int(rng.integer(-10, kHeight + 10)), {0, 255, 255}};
    const std::int64_t side_c = edge_function(a, b, c.x, c.y), side_d = edge_function(a, b, d.x, d.y);
    if (side_c == 0 || side_d == 0 || (side_c > 0) == (side_d > 0)) continue;  // c and d on opposite sides
    FrameBuffer frame(kWidth, kHeight);
    scan_convert_triangle(frame, a, b, c);  // yellow
    const Vertex cyan_a{a.x, a.y, d.color}, cyan_b{b.x, b.y, d.color};
    scan_convert_triangle(frame, cyan_b, cyan_a, d);  // cyan, drawn later; the shared edge given the other way
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const bool in_first = inside_closed_triangle(a, b, c, x, y), in_second = inside_closed_triangle(a, b, d, x, y);
        const bool on_shared_edge = edge_function(a, b, x, y) == 0 && in_first;
        ASSERT_EQ(in_first && in_second, on_shared_edge);
        const Rgb8 p = frame.pixel(x, y);
        if (in_second) {
          ASSERT_EQ(p[0], 0);  // cyan wins wherever the second triangle reaches, the edge included
          ASSERT_EQ(p[2], 255);
        } else if (in_first) {
          ASSERT_EQ(p[2], 0);
        } else {
          ASSERT_EQ(p[1], 0);
        }
        on_edge += on_shared_edge;
      }
  }
  EXPECT_GT(on_edge, 200);
}

TEST(RasterRandom, OnlyVisibleScanLinesAreWalked) {
  FrameBuffer frame(16, 12);
  ScanTrace trace;
  scan_convert_triangle(frame, {-1000000, -1000000, {255, 0, 0}}, {1000000, -999999, {0, 255, 0}},
                        {3, 1000000, {0, 0, 255}}, &trace);
  ASSERT_EQ(trace.lines.size(), 12u);
  for (int y = 0; y < 12; ++y) {
    EXPECT_EQ(trace.lines[std::size_t(y)].y, y);
    EXPECT_EQ(trace.lines[std::size_t(y)].first, 0);
    EXPECT_EQ(trace.lines[std::size_t(y)].last, 15);
  }
}

TEST(RasterRandom, TraceRecordsTheSpecsQuantities) {
  // The triangle of raster_ascii.MiddleVertexLeftOfTheLongEdge: L02 x = 1 + y on the right.
  FrameBuffer frame(7, 5);
  ScanTrace trace;
  scan_convert_triangle(frame, {5, 4, {}}, {1, 0, {}}, {0, 2, {}}, &trace);
  EXPECT_EQ(trace.order[0], 1);
  EXPECT_EQ(trace.order[1], 2);
  EXPECT_EQ(trace.order[2], 0);
  EXPECT_FALSE(trace.long_edge_left);
  ASSERT_EQ(trace.lines.size(), 5u);
  const double expected_left[5] = {1, 0.5, 0, 2.5, 5};
  for (int y = 0; y < 5; ++y) {
    const TracedScanLine& line = trace.lines[std::size_t(y)];
    EXPECT_EQ(line.half, y < 2 ? 0 : 1);
    EXPECT_DOUBLE_EQ(line.x_left, expected_left[y]);
    EXPECT_DOUBLE_EQ(line.x_right, 1.0 + y);
    EXPECT_EQ(line.first, int(std::ceil(expected_left[y])));
    EXPECT_EQ(line.last, 1 + y);
  }
}

TEST(RasterRandom, RefusesCoordinatesBeyondTheLimitAndColorsOutsideTheRange) {
  FrameBuffer frame(4, 4);
  EXPECT_THROW(scan_convert_triangle(frame, {0, 0, {}}, {kMaxCoordinate + 1, 0, {}}, {0, 1, {}}), Error);
  EXPECT_NO_THROW(scan_convert_triangle(frame, {0, 0, {}}, {kMaxCoordinate, -kMaxCoordinate, {}},
                                        {-kMaxCoordinate, kMaxCoordinate, {}}));
  EXPECT_THROW(scan_convert_triangle(frame, {0, 0, {255.5, 0, 0}}, {3, 0, {}}, {0, 3, {}}), Error);
  EXPECT_THROW(scan_convert_triangle(frame, {0, 0, {}}, {3, 0, {0, -1, 0}}, {0, 3, {}}), Error);
  EXPECT_THROW(scan_convert_triangle(frame, {0, 0, {}}, {3, 0, {}}, {0, 3, {0, 0, std::nan("")}}), Error);
}

}  // namespace
}  // namespace cglab::raster
