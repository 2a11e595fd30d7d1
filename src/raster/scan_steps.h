// Stepping through one triangle's scan conversion (the raster lab's step mode):
// the algorithm's order of work as a sequence of steps — on each visited scan line first the
// line itself (its edges, xL, xR, ⌈xL⌉, ⌊xR⌋, R_L, R_R, ΔR, the initial R: scan_trace.h), then
// each pixel of its span inside the frame buffer, left to right — and the frame buffer as it is
// after any number of them: the pixels set so far come from the real rasterizer's result, the
// rest from the frame buffer before the triangle.
#pragma once

#include <cstddef>
#include <vector>

#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"
#include "raster/scan_trace.h"

namespace cglab::raster {

class ScanSteps {
 public:
  struct Step {
    std::size_t line;  // index into lines()
    int x;             // the pixel set by this step; kLineStart for the line's own step
  };
  static constexpr int kLineStart = -2147483647 - 1;

  // Draws `triangle` onto a copy of `before` (the frame buffer holding the earlier triangles).
  ScanSteps(const FrameBuffer& before, const Triangle& triangle);

  const std::vector<ScanLineValues>& lines() const { return lines_; }
  const std::vector<Step>& steps() const { return steps_; }
  const FrameBuffer& before() const { return before_; }
  const FrameBuffer& after() const { return after_; }

  // The frame buffer after the first `count` steps (count clamped to 0 … steps().size()).
  FrameBuffer frame_after(std::size_t count) const;

  // For stepping line by line with `done` steps done: the first line step after index `at`
  // (steps().size() when none), and the last line step before index `at` (0 when none). Done up
  // to next_line_step(done) completes the current line (or the next, at a line's end); done up to
  // line_step_before(done) takes back the current line (or the previous, at a line's end).
  std::size_t next_line_step(std::size_t at) const;
  std::size_t line_step_before(std::size_t at) const;

  // The spec's running value R (and G, B) at pixel x of a line: R_L + (⌈xL⌉ − xL)·ΔR + (x − ⌈xL⌉)·ΔR.
  static Vec3d color_at(const ScanLineValues& line, int x);

 private:
  FrameBuffer before_, after_;
  std::vector<ScanLineValues> lines_;
  std::vector<Step> steps_;
};

}  // namespace cglab::raster
