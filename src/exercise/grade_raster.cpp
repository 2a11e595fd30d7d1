// The raster battery (Assignment 1): a triangle is drawn by the student's scan_convert_triangle
// and by cglab's scan conversion; coverage must be exact (the pixels ⌈xL⌉ … ⌊xR⌋ of every scan
// line, raster/scan_trace.h) and every colour within one level of the reference
// (raster/scan_convert_reference.h). The first scan line, bottom to top, where they part is the
// report: which pixels the student covered, which the rule gives, and the rule's numbers.
#include <cmath>
#include <string>
#include <vector>

#include "exercise/grader.h"
#include "raster/scan_convert_reference.h"
#include "raster/scan_trace.h"

namespace cglab::exercise {
namespace {

constexpr int kMaxSide = 1024;

std::string span_text(const std::vector<int>& xs) {
  if (xs.empty()) return "nothing";
  std::string out = "x=";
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

int level(double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); }

std::string rgb_text(const int rgb[3]) {
  return "(" + std::to_string(rgb[0]) + "," + std::to_string(rgb[1]) + "," + std::to_string(rgb[2]) + ")";
}

void check_triangle(StudentCalls& student, int width, int height, const raster::Triangle& t) {
  std::vector<double> arguments = {double(width), double(height)};
  for (const auto& v : t)
    arguments.insert(arguments.end(), {double(v.x), double(v.y), v.color.x, v.color.y, v.color.z});
  const std::vector<double> out = student.call("scan_convert_triangle", std::move(arguments));
  if (out.empty() || out[0] != 0)
    throw CaseFailure{"scan_convert_triangle called set_pixel more than 4 times per pixel of the frame buffer"};
  // The student's frame: the last colour set at each pixel.
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  std::vector<char> covered(pixels, 0);
  std::vector<double> color(pixels * 3, 0.0);
  for (std::size_t k = 1; k + 5 <= out.size(); k += 5) {
    if (!(out[k] >= 0 && out[k] < width && out[k + 1] >= 0 && out[k + 1] < height)) continue;
    const std::size_t at = std::size_t(out[k + 1]) * std::size_t(width) + std::size_t(out[k]);
    covered[at] = 1;
    for (int c = 0; c < 3; ++c) color[at * 3 + std::size_t(c)] = out[k + 2 + std::size_t(c)];
  }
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
      if (covered[std::size_t(y) * std::size_t(width) + std::size_t(x)]) student_xs.push_back(x);
    if (line)
      for (int x = std::max(line->first, 0); x <= std::min(line->last, width - 1); ++x) rule_xs.push_back(x);
    const std::string where = "scan line y=" + std::to_string(y);
    if (student_xs != rule_xs) {
      std::string why;
      if (!line) {
        why = "the triangle does not reach this line";
      } else if (rule_xs.empty()) {
        why = "no pixel center lies in ceil(xL)..floor(xR) = ceil(" + number_text(line->x_left) + ")..floor(" +
              number_text(line->x_right) + ")";
      } else if (student_xs.empty() || student_xs.front() != rule_xs.front()) {
        why = "ceil(xL)=ceil(" + number_text(line->x_left) + ")=" + std::to_string(line->first);
      } else if (student_xs.back() != rule_xs.back()) {
        why = "floor(xR)=floor(" + number_text(line->x_right) + ")=" + std::to_string(line->last);
      } else {
        why = "every pixel from ceil(xL) to floor(xR)";
      }
      throw CaseFailure{where + " covers " + span_text(student_xs) + ", the rule gives " +
                        (rule_xs.empty() ? std::string("nothing") : span_text(rule_xs).substr(2)) + ": " + why};
    }
    for (int x : rule_xs) {
      const std::size_t at = std::size_t(y) * std::size_t(width) + std::size_t(x);
      const auto expected = reference.pixel(x, y);
      int got[3], want[3];
      bool differs = false;
      for (int c = 0; c < 3; ++c) {
        got[c] = level(color[at * 3 + std::size_t(c)]);
        want[c] = expected[std::size_t(c)];
        differs = differs || std::abs(got[c] - want[c]) > 1;
      }
      if (differs) {
        const double start[3] = {line->start.x, line->start.y, line->start.z};
        const double delta[3] = {line->delta.x, line->delta.y, line->delta.z};
        const double left[3] = {line->color_left.x, line->color_left.y, line->color_left.z};
        throw CaseFailure{"pixel (" + std::to_string(x) + "," + std::to_string(y) + ") has colour " + rgb_text(got) +
                          ", the rule gives " + rgb_text(want) + " (within 1): R_L=" + vector_text(left, 3) +
                          " at xL=" + number_text(line->x_left) + ", the span starts at " + vector_text(start, 3) +
                          " at x=ceil(xL)=" + std::to_string(line->first) + " and adds dR=" + vector_text(delta, 3) +
                          " per pixel"};
      }
    }
  }
}

raster::Vertex vertex(int x, int y, double r, double g, double b) { return {x, y, Vec3d{r, g, b}}; }

void add_triangle(std::vector<GradeCase>& cases, std::string name, int width, int height, raster::Triangle t) {
  cases.push_back({std::move(name), 1, [width, height, t](StudentCalls& s) { check_triangle(s, width, height, t); }});
}

void spec_cases(std::vector<GradeCase>& cases) {
  struct Spec {
    const char* what;
    int v[6];
  };
  const Spec specs[] = {
      {"general, the middle vertex on the right", {3, 2, 28, 9, 10, 21}},
      {"general, the middle vertex on the left", {25, 2, 4, 11, 20, 22}},
      {"flat bottom", {4, 3, 27, 3, 15, 20}},
      {"flat top", {5, 20, 26, 20, 14, 2}},
      {"thin sliver", {1, 1, 30, 3, 2, 2}},
      {"zero area: a segment", {2, 2, 10, 10, 18, 18}},
      {"three equal vertices: one pixel", {7, 7, 7, 7, 7, 7}},
      {"partly outside the frame buffer", {-10, 5, 40, -8, 15, 30}},
      {"steep edges", {15, 0, 17, 23, 14, 12}},
  };
  int number = 1;
  for (const Spec& s : specs) {
    add_triangle(
        cases, "triangle " + std::to_string(number++) + " (" + s.what + ")", 32, 24,
        {vertex(s.v[0], s.v[1], 255, 0, 0), vertex(s.v[2], s.v[3], 0, 255, 0), vertex(s.v[4], s.v[5], 0, 0, 255)});
  }
  add_triangle(cases, "triangle " + std::to_string(number) + " (one colour)", 32, 24,
               {vertex(3, 2, 90, 140, 200), vertex(28, 9, 90, 140, 200), vertex(10, 21, 90, 140, 200)});
}

void random_cases(std::vector<GradeCase>& cases, Rng& rng) {
  for (int i = 1; i <= 16; ++i) {
    raster::Triangle t;
    for (auto& v : t)
      v = vertex(int(rng.integer(-8, 56)), int(rng.integer(-8, 40)), double(rng.integer(0, 255)),
                 double(rng.integer(0, 255)), double(rng.integer(0, 255)));
    add_triangle(cases, "random triangle " + std::to_string(i), 48, 32, t);
  }
}

bool file_case(std::vector<GradeCase>& cases, const CaseLine& line) {
  if (line.keyword() != "triangle") return false;
  line.expect(18, "triangle W H X0 Y0 X1 Y1 X2 Y2 R0 G0 B0 R1 G1 B1 R2 G2 B2");
  const int width = int(line.integer(1, 1, kMaxSide)), height = int(line.integer(2, 1, kMaxSide));
  raster::Triangle t;
  for (int k = 0; k < 3; ++k) {
    const auto limit = raster::kReferenceMaxCoordinate;
    t[std::size_t(k)] = vertex(
        int(line.integer(3 + 2 * std::size_t(k), -limit, limit)),
        int(line.integer(4 + 2 * std::size_t(k), -limit, limit)), double(line.integer(9 + 3 * std::size_t(k), 0, 255)),
        double(line.integer(10 + 3 * std::size_t(k), 0, 255)), double(line.integer(11 + 3 * std::size_t(k), 0, 255)));
  }
  add_triangle(cases, line.where() + " triangle", width, height, t);
  return true;
}

}  // namespace

const LabBattery& raster_battery() {
  static const LabBattery battery{spec_cases, random_cases, file_case, "triangle"};
  return battery;
}

}  // namespace cglab::exercise
