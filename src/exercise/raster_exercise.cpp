// See raster_exercise.h. The reference is raster/scan_trace.h (which pixels each scan line
// covers, from the exact rasterizer, and the line's xL, xR, R_L, ΔR and start) and
// raster/scan_convert_reference.h (the spec's algorithm in doubles: the colours).
#include "exercise/raster_exercise.h"

#include <algorithm>
#include <cmath>

#include "exercise/grader.h"
#include "raster/scan_convert_reference.h"
#include "raster/scan_trace.h"

namespace cglab::exercise {
namespace {

std::string span_text(const std::vector<int>& xs) {
  if (xs.empty()) return "nothing";
  std::string out;
  std::size_t i = 0;
  while (i < xs.size()) {
    std::size_t j = i;
    while (j + 1 < xs.size() && xs[j + 1] == xs[j] + 1) ++j;
    if (i > 0) out += ",";
    out += std::to_string(xs[i]) + ".." + std::to_string(xs[j]);
    i = j + 1;
  }
  return out;
}

std::string rgb_text(const raster::Rgb8& rgb) {
  return "(" + std::to_string(rgb[0]) + "," + std::to_string(rgb[1]) + "," + std::to_string(rgb[2]) + ")";
}

// The first x in one of the two lists and not the other.
int first_difference(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> both;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return both.empty() ? 0 : both.front();
}

}  // namespace

std::vector<double> scan_convert_arguments(int width, int height, const raster::Triangle& triangle) {
  std::vector<double> arguments = {double(width), double(height)};
  for (const auto& v : triangle)
    arguments.insert(arguments.end(), {double(v.x), double(v.y), v.color.x, v.color.y, v.color.z});
  return arguments;
}

raster::Rgb8 StudentFrame::pixel(int x, int y) const {
  const std::size_t at = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
  raster::Rgb8 rgb{};
  for (std::size_t c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround(std::clamp(color[at + c], 0.0, 255.0)));
  return rgb;
}

StudentFrame student_frame(int width, int height, const std::vector<double>& answer) {
  StudentFrame frame;
  frame.width = width, frame.height = height;
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  frame.covered.assign(pixels, 0);
  frame.color.assign(pixels * 3, 0.0);
  frame.overflow = answer.empty() || answer[0] != 0;
  for (std::size_t k = 1; k + 5 <= answer.size(); k += 5) {
    if (!(answer[k] >= 0 && answer[k] < width && answer[k + 1] >= 0 && answer[k + 1] < height)) continue;
    const std::size_t at = std::size_t(answer[k + 1]) * std::size_t(width) + std::size_t(answer[k]);
    frame.covered[at] = 1;
    for (std::size_t c = 0; c < 3; ++c) frame.color[at * 3 + c] = answer[k + 2 + c];
  }
  return frame;
}

std::optional<RasterDivergence> first_divergence(const StudentFrame& student, const raster::Triangle& t) {
  const int width = student.width, height = student.height;
  const auto lines = raster::trace_scan_lines(width, height, t[0], t[1], t[2]);
  raster::FrameBuffer reference(width, height);
  raster::scan_convert_triangle_reference(reference, t[0], t[1], t[2]);
  std::size_t next_line = 0;
  for (int y = 0; y < height; ++y) {
    const raster::ScanLineValues* line = nullptr;
    while (next_line < lines.size() && lines[next_line].y < y) ++next_line;
    if (next_line < lines.size() && lines[next_line].y == y) line = &lines[next_line];
    std::vector<int> student_xs, rule_xs;
    for (int x = 0; x < width; ++x)
      if (student.set(x, y)) student_xs.push_back(x);
    if (line)
      for (int x = std::max(line->first, 0); x <= std::min(line->last, width - 1); ++x) rule_xs.push_back(x);
    if (student_xs != rule_xs) {
      std::string why;
      if (!line) {
        why = "the triangle does not reach this line";
      } else if (rule_xs.empty()) {
        why = "no pixel centre lies in ceil(xL)..floor(xR) = ceil(" + number_text(line->x_left) + ")..floor(" +
              number_text(line->x_right) + ")";
      } else if (student_xs.empty() || student_xs.front() != rule_xs.front()) {
        why = "ceil(xL)=ceil(" + number_text(line->x_left) + ")=" + std::to_string(line->first);
      } else if (student_xs.back() != rule_xs.back()) {
        why = "floor(xR)=floor(" + number_text(line->x_right) + ")=" + std::to_string(line->last);
      } else {
        why = "every pixel from ceil(xL) to floor(xR)";
      }
      return RasterDivergence{first_difference(student_xs, rule_xs), y,
                              "scan line y=" + std::to_string(y) + " covers " +
                                  (student_xs.empty() ? "nothing" : "x=" + span_text(student_xs)) +
                                  ", the rule gives " + span_text(rule_xs) + ": " + why};
    }
    for (int x : rule_xs) {
      const raster::Rgb8 got = student.pixel(x, y), want = reference.pixel(x, y);
      bool differs = false;
      for (std::size_t c = 0; c < 3; ++c) differs = differs || std::abs(int(got[c]) - int(want[c])) > 1;
      if (!differs) continue;
      const double start[3] = {line->start.x, line->start.y, line->start.z};
      const double delta[3] = {line->delta.x, line->delta.y, line->delta.z};
      const double left[3] = {line->color_left.x, line->color_left.y, line->color_left.z};
      return RasterDivergence{
          x, y,
          "pixel (" + std::to_string(x) + "," + std::to_string(y) + ") has colour " + rgb_text(got) +
              ", the rule gives " + rgb_text(want) + " (within 1): R_L=" + vector_text(left, 3) +
              " at xL=" + number_text(line->x_left) + ", the span starts at " + vector_text(start, 3) +
              " at x=ceil(xL)=" + std::to_string(line->first) + " and adds dR=" + vector_text(delta, 3) + " per pixel"};
    }
  }
  return std::nullopt;
}

}  // namespace cglab::exercise
