// Steps of one triangle's scan conversion (see scan_steps.h).
#include "raster/scan_steps.h"

#include <algorithm>

namespace cglab::raster {

ScanSteps::ScanSteps(const FrameBuffer& before, const Triangle& triangle)
    : before_(before),
      after_(before),
      lines_(trace_scan_lines(before.width(), before.height(), triangle[0], triangle[1], triangle[2])) {
  scan_convert_triangle(after_, triangle[0], triangle[1], triangle[2]);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    steps_.push_back({k, kLineStart});
    const int first = std::max(lines_[k].first, 0), last = std::min(lines_[k].last, before.width() - 1);
    for (int x = first; x <= last; ++x) steps_.push_back({k, x});
  }
}

FrameBuffer ScanSteps::frame_after(std::size_t count) const {
  FrameBuffer frame = before_;
  count = std::min(count, steps_.size());
  for (std::size_t k = 0; k < count; ++k) {
    const Step& step = steps_[k];
    if (step.x == kLineStart) continue;
    const int y = lines_[step.line].y;
    frame.set_pixel(step.x, y, after_.pixel(step.x, y));
  }
  return frame;
}

std::size_t ScanSteps::next_line_step(std::size_t at) const {
  for (std::size_t k = at + 1; k < steps_.size(); ++k)
    if (steps_[k].x == kLineStart) return k;
  return steps_.size();
}

std::size_t ScanSteps::line_step_before(std::size_t at) const {
  for (std::size_t k = std::min(at, steps_.size()); k-- > 0;)
    if (steps_[k].x == kLineStart) return k;
  return 0;
}

Vec3d ScanSteps::color_at(const ScanLineValues& line, int x) {
  return line.start + line.delta * double(x - line.first);
}

}  // namespace cglab::raster
