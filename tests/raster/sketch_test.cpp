// raster::Sketch against plain geometry computed per pixel here: a thick line covers the pixels
// whose centers lie well within half its width of the segment and none well outside, a disk its
// circle, an arrow reaches its tip exactly, dashes leave gaps where the pattern says, and the
// digits are the 3 × 5 glyphs drawn block by block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "raster/sketch.h"

namespace cglab::raster {
namespace {

constexpr Rgb8 kInk{200, 100, 50};

bool inked(const FrameBuffer& frame, int x, int y) { return frame.pixel(x, y) == kInk; }

double distance_to_segment(double px, double py, Vec2d a, Vec2d b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((px - a.x) * dx + (py - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}

// Pixels that must be inked (distance < inner) and must not be (distance > outer).
void expect_band(const FrameBuffer& frame, const std::function<double(int, int)>& distance, double inner,
                 double outer) {
  int missing = 0, extra = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const double d = distance(x, y);
      missing += d < inner && !inked(frame, x, y);
      extra += d > outer && inked(frame, x, y);
    }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(extra, 0);
}

TEST(Sketch, ThickLinesCoverTheirBand) {
  for (const auto& [a, b, width] :
       {std::tuple{Vec2d(5, 7), Vec2d(90, 40), 6.0}, std::tuple{Vec2d(50, 3), Vec2d(52, 60), 4.0},
        std::tuple{Vec2d(10.4, 50.6), Vec2d(80.2, 50.6), 3.0}}) {
    FrameBuffer frame(100, 64);
    Sketch(frame).line(a, b, width, kInk);
    const Vec2d from = a, to = b;  // copies for the lambda (clang 14: no captured bindings)
    // Rounding each corner to a pixel moves an edge by at most √2/2.
    expect_band(
        frame, [&](int x, int y) { return distance_to_segment(x, y, from, to); }, width / 2 - 0.75, width / 2 + 0.75);
  }
}

TEST(Sketch, DisksCoverTheirCircle) {
  FrameBuffer frame(64, 64);
  Sketch(frame).disk({30.3, 33.8}, 12, kInk);
  // The 24-gon lies between 12·cos(7.5°) and 12 from the center, corners rounded by √2/2.
  expect_band(
      frame, [](int x, int y) { return std::hypot(x - 30.3, y - 33.8); }, 12 * std::cos(pi / 24) - 0.75, 12.75);
}

TEST(Sketch, ArrowsEndExactlyAtTheirTipAndThinLinesAtTheirEnds) {
  FrameBuffer frame(80, 80);
  Sketch sketch(frame);
  sketch.arrow({5.2, 5.4}, {70.4, 61.3}, 1, 9, kInk);
  EXPECT_TRUE(inked(frame, 70, 61));
  EXPECT_TRUE(inked(frame, 5, 5));
  EXPECT_FALSE(inked(frame, 72, 63));  // nothing beyond the tip
  sketch.line({10, 70}, {11, 78}, 1, kInk);
  EXPECT_TRUE(inked(frame, 10, 70));
  EXPECT_TRUE(inked(frame, 11, 78));
}

TEST(Sketch, DashesAlternate) {
  FrameBuffer frame(100, 10);
  Sketch(frame).polyline({{0, 5}, {40, 5}, {99, 5}}, 3, kInk, 10);  // on 0–10, off 10–20, …, across the joint
  for (int x = 0; x < 100; ++x) {
    const double phase = std::fmod(x, 20.0);
    if (phase > 2 && phase < 8) {
      EXPECT_TRUE(inked(frame, x, 5)) << x;
    }
    if (phase > 12 && phase < 18) {
      EXPECT_FALSE(inked(frame, x, 5)) << x;
    }
  }
}

TEST(Sketch, DigitsAreTheGlyphsBlockByBlock) {
  FrameBuffer frame(40, 20);
  Sketch(frame).digits({1, 2}, "1x7", 2, kInk);  // 'x' leaves a gap of one glyph
  // Rows top to bottom: "1" is .#. ##. .#. .#. ###, "7" is ### ..# ..# ..# ..#.
  const std::string one[5] = {".#.", "##.", ".#.", ".#.", "###"}, seven[5] = {"###", "..#", "..#", "..#", "..#"};
  for (int row = 0; row < 5; ++row)
    for (int column = 0; column < 3; ++column)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int y = 2 + (4 - row) * 2 + dy;
          EXPECT_EQ(inked(frame, 1 + column * 2 + dx, y), one[row][std::size_t(column)] == '#') << row << "," << column;
          EXPECT_EQ(inked(frame, 1 + (8 + column) * 2 + dx, y), seven[row][std::size_t(column)] == '#')
              << row << "," << column;
          EXPECT_FALSE(inked(frame, 1 + (4 + column) * 2 + dx, y));
        }
  FrameBuffer small(3, 3);
  Sketch(small).digits({-2, -4}, "8", 3, kInk);  // clipped, no crash
}

}  // namespace
}  // namespace cglab::raster
