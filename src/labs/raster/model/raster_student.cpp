// The raster lab with a student's scan_convert_triangle (raster_model.h, docs/exercises.md): each
// triangle drawn by the student's library in its child process (exercise/student_library.h),
// cglab's scan conversion where the library has no such function, reports "not implemented" or
// fails (the lab goes on and says so), the first divergence found as the grader finds it
// (exercise/raster_exercise.h), and the student and difference views.
#include <algorithm>
#include <cmath>

#include "exercise/wire.h"
#include "labs/raster/model/raster_model.h"
#include "raster/scan_trace.h"

namespace cglab {

namespace {

bool same_triangles(const std::vector<raster::Triangle>& a, const std::vector<raster::Triangle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k)
      if (a[i][k].x != b[i][k].x || a[i][k].y != b[i][k].y || !(a[i][k].color == b[i][k].color)) return false;
  return true;
}

// The pixels the rule covers (raster/scan_trace.h), marked in `covered`.
void mark_rule_coverage(int width, int height, const raster::Triangle& t, std::vector<char>& covered) {
  for (const auto& line : raster::trace_scan_lines(width, height, t[0], t[1], t[2]))
    for (int x = std::max(line.first, 0); x <= std::min(line.last, width - 1); ++x)
      covered[std::size_t(line.y) * std::size_t(width) + std::size_t(x)] = 1;
}

// A student's call budget: the whole frame's triangles, one batch.
constexpr double kBatchSeconds = 2.0;

}  // namespace

void RasterModel::sync_student() {
  if (!student_) return;
  const auto& triangles = canvas_.triangles();
  if (student_frame_ && student_width_ == width_ && student_height_ == height_ &&
      same_triangles(student_triangles_, triangles))
    return;
  student_triangles_ = triangles;
  student_width_ = width_, student_height_ = height_;
  const int w = canvas_.frame().width(), h = canvas_.frame().height();
  raster::FrameBuffer frame(w, h);
  student_covered_.assign(std::size_t(w) * std::size_t(h), 0);
  reference_covered_ = student_covered_;
  divergence_.reset();
  student_compared_ = 0;
  std::string whose = "yours";
  const long long deadline = exercise::monotonic_ms() + static_cast<long long>(kBatchSeconds * 1000);
  bool given_up = false;  // after a crash or a hang, the rest of the batch is the reference's
  if (!student_broken_.empty()) {
    whose = student_broken_;
    given_up = true;
  } else if (!student_->loads()) {
    whose = "cglab's: your library cannot be used (" + student_->load_error() + ")";
    given_up = true;
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const raster::Triangle& t = triangles[i];
    mark_rule_coverage(w, h, t, reference_covered_);
    std::optional<exercise::StudentFrame> mine;
    if (!given_up) {
      exercise::CallOutcome outcome = student_->call(0, exercise::scan_convert_arguments(w, h, t), deadline);
      const bool finite =
          std::all_of(outcome.values.begin(), outcome.values.end(), [](double v) { return std::isfinite(v); });
      if (outcome.done() && finite) {
        mine = exercise::student_frame(w, h, outcome.values);
      } else {
        const std::string why = outcome.kind == exercise::CallOutcome::Kind::missing ? "not in your library"
                                : outcome.done()                                     ? "yours returned NaN"
                                                                                     : "yours: " + outcome.describe();
        whose = "cglab's from triangle " + std::to_string(i + 1) + " on (" + why + ")";
        given_up = outcome.kind != exercise::CallOutcome::Kind::done;
        // A crash or a hang is not tried again on every change: the lab stays on the reference.
        if (outcome.kind == exercise::CallOutcome::Kind::crashed ||
            outcome.kind == exercise::CallOutcome::Kind::timed_out)
          student_broken_ = "cglab's (yours " + outcome.describe() + " on a triangle; the lab stays on its own)";
      }
    }
    if (!mine) {  // the reference, drawn in the student's frame
      raster::scan_convert_triangle(frame, t[0], t[1], t[2]);
      mark_rule_coverage(w, h, t, student_covered_);
      continue;
    }
    ++student_compared_;
    if (!divergence_)
      if (auto at = exercise::first_divergence(*mine, t)) divergence_ = Divergence{i, *at};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (mine->set(x, y)) {
          frame.set_pixel(x, y, mine->pixel(x, y));
          student_covered_[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 1;
        }
  }
  if (triangles.empty()) whose = student_->loads() ? "yours" : whose;
  student_notes_ = {"scan_convert_triangle: " + whose};
  student_frame_ = std::move(frame);
}

raster::FrameBuffer RasterModel::student_view_frame() const {
  const raster::FrameBuffer& reference = canvas_.frame();
  raster::FrameBuffer shown = *student_frame_;
  const int w = shown.width(), h = shown.height();
  if (view() == View::difference) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t at = std::size_t(y) * std::size_t(w) + std::size_t(x);
        const raster::Rgb8 a = reference.pixel(x, y), b = student_frame_->pixel(x, y);
        bool colour_differs = false;
        for (std::size_t c = 0; c < 3; ++c) colour_differs = colour_differs || std::abs(int(a[c]) - int(b[c])) > 1;
        raster::Rgb8 out = {std::uint8_t(a[0] / 4), std::uint8_t(a[1] / 4), std::uint8_t(a[2] / 4)};
        if (reference_covered_[at] && !student_covered_[at])
          out = {255, 40, 40};
        else if (!reference_covered_[at] && student_covered_[at])
          out = {40, 255, 40};
        else if (colour_differs)
          out = {255, 230, 0};
        shown.set_pixel(x, y, out);
      }
  }
  if (divergence_) {  // a ring two pixels out around the first divergence, and its scan line marked
    const int mx = divergence_->at.x, my = divergence_->at.y;
    for (int x = 0; x < w; x += 2)
      if (std::abs(x - mx) > 2) shown.set_pixel(x, my, {90, 160, 255});
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = mx + dx, y = my + dy;
        if ((std::abs(dx) == 2 || std::abs(dy) == 2) && x >= 0 && y >= 0 && x < w && y < h)
          shown.set_pixel(x, y, {255, 255, 255});
      }
  }
  return shown;
}

}  // namespace cglab
