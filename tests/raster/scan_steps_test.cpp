// raster::ScanSteps (the raster lab's step mode) against independent facts: the
// pixels set after any number of steps are exactly the first ones of the closed triangle's pixels
// in scan order (bottom to top, left to right; exact_coverage.h, no scan lines), each visited line
// contributes one step before its pixels, all steps give the rasterizer's frame, none the frame
// before, line stepping lands at line ends, and the running color R matches the drawn pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "exact_coverage.h"
#include "raster/scan_steps.h"

namespace cglab::raster {
namespace {

const Triangle kTriangle{Vertex{3, 2, {250, 20, 10}}, Vertex{29, 9, {10, 240, 30}}, Vertex{11, 22, {20, 30, 250}}};

// The triangle's pixels in the order a scan conversion sets them.
std::vector<std::pair<int, int>> pixels_in_scan_order(const Triangle& t, int width, int height) {
  std::vector<std::pair<int, int>> pixels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (testing::inside_closed_triangle(t[0], t[1], t[2], x, y)) pixels.push_back({x, y});
  return pixels;
}

int lit(const FrameBuffer& frame) {
  int count = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) count += frame.pixel(x, y) != Rgb8{0, 0, 0};
  return count;
}

TEST(ScanSteps, PixelsAppearInScanOrderOneStepEach) {
  const FrameBuffer black(32, 24);
  const ScanSteps steps(black, kTriangle);
  const auto order = pixels_in_scan_order(kTriangle, 32, 24);
  // One step per visited line (y 2 … 22) and one per pixel.
  ASSERT_EQ(steps.lines().size(), 21u);
  ASSERT_EQ(steps.steps().size(), steps.lines().size() + order.size());
  EXPECT_EQ(lit(steps.frame_after(0)), 0);
  std::size_t pixels = 0, lines = 0;
  for (std::size_t done = 1; done <= steps.steps().size(); ++done) {
    const ScanSteps::Step& step = steps.steps()[done - 1];
    if (step.x == ScanSteps::kLineStart) {
      EXPECT_EQ(steps.lines()[step.line].y, 2 + int(lines)) << "lines bottom to top";
      ++lines;
    } else {
      ASSERT_LT(pixels, order.size());
      EXPECT_EQ(std::pair(step.x, steps.lines()[step.line].y), order[pixels]) << "step " << done;
      ++pixels;
    }
    const FrameBuffer frame = steps.frame_after(done);
    EXPECT_EQ(lit(frame), int(pixels)) << "step " << done;
    if (step.x != ScanSteps::kLineStart) {
      EXPECT_NE(frame.pixel(step.x, steps.lines()[step.line].y), (Rgb8{0, 0, 0}));
    }
  }
  FrameBuffer drawn(32, 24);
  scan_convert_triangle(drawn, kTriangle[0], kTriangle[1], kTriangle[2]);
  const FrameBuffer all = steps.frame_after(steps.steps().size() + 5);  // clamped
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) EXPECT_EQ(all.pixel(x, y), drawn.pixel(x, y)) << x << "," << y;
}

TEST(ScanSteps, EarlierTrianglesStayAndLaterPixelsOverwrite) {
  FrameBuffer before(32, 24);
  before.clear({7, 8, 9});
  const ScanSteps steps(before, kTriangle);
  const FrameBuffer none = steps.frame_after(0);
  const FrameBuffer some = steps.frame_after(steps.steps().size() / 2);
  int kept = 0, changed = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      EXPECT_EQ(none.pixel(x, y), (Rgb8{7, 8, 9}));
      (some.pixel(x, y) == Rgb8{7, 8, 9} ? kept : changed)++;
    }
  EXPECT_GT(kept, 0);
  EXPECT_GT(changed, 0);
}

TEST(ScanSteps, LineSteppingEndsAtLineEnds) {
  const FrameBuffer black(32, 24);
  const ScanSteps steps(black, kTriangle);
  const auto order = pixels_in_scan_order(kTriangle, 32, 24);
  std::size_t done = 0;
  for (int line = 0; line < 21; ++line) {
    done = steps.next_line_step(done);
    // Exactly the pixels of lines y ≤ 2 + line.
    const auto expected = std::count_if(order.begin(), order.end(), [&](auto p) { return p.second <= 2 + line; });
    EXPECT_EQ(lit(steps.frame_after(done)), expected) << "line " << line;
  }
  EXPECT_EQ(done, steps.steps().size());
  EXPECT_EQ(steps.next_line_step(done), steps.steps().size());
  // Back: each step undoes one line, from the middle of one it goes to that line's start.
  std::size_t back = steps.line_step_before(done);
  EXPECT_EQ(lit(steps.frame_after(back)),
            std::count_if(order.begin(), order.end(), [](auto p) { return p.second <= 21; }));
  back = steps.line_step_before(back + 2);  // two steps into line 22: back to its start
  EXPECT_EQ(lit(steps.frame_after(back)),
            std::count_if(order.begin(), order.end(), [](auto p) { return p.second <= 21; }));
  EXPECT_EQ(steps.line_step_before(0), 0u);
  EXPECT_EQ(steps.line_step_before(1), 0u);
}

TEST(ScanSteps, RunningColorIsThePixelsColor) {
  const FrameBuffer black(32, 24);
  const ScanSteps steps(black, kTriangle);
  for (const ScanSteps::Step& step : steps.steps()) {
    if (step.x == ScanSteps::kLineStart) continue;
    const ScanLineValues& line = steps.lines()[step.line];
    const Vec3d c = ScanSteps::color_at(line, step.x);
    const Rgb8 p = steps.after().pixel(step.x, line.y);
    EXPECT_LE(std::abs(c.x - p[0]), 1.0) << step.x << "," << line.y;
    EXPECT_LE(std::abs(c.y - p[1]), 1.0);
    EXPECT_LE(std::abs(c.z - p[2]), 1.0);
  }
}

TEST(ScanSteps, ClippedSpansStepOnlyVisiblePixels) {
  const FrameBuffer black(10, 8);
  const Triangle far{Vertex{-50, -40, {255, 255, 255}}, Vertex{60, 3, {255, 255, 255}}, Vertex{4, 70, {255, 255, 255}}};
  const ScanSteps steps(black, far);
  ASSERT_EQ(steps.lines().size(), 8u);
  EXPECT_EQ(steps.steps().size(), 8u + std::size_t(pixels_in_scan_order(far, 10, 8).size()));
  for (const ScanSteps::Step& step : steps.steps()) {
    if (step.x != ScanSteps::kLineStart) {
      EXPECT_TRUE(step.x >= 0 && step.x < 10);
    }
  }
}

}  // namespace
}  // namespace cglab::raster
