// The raster battery (Assignment 1): triangles drawn by the student's scan_convert_triangle and
// compared with cglab's scan conversion by raster_exercise.h (coverage exact, colours within one
// level); the first scan line, bottom to top, where they part is the report.
#include <cmath>
#include <string>
#include <vector>

#include "exercise/grader.h"
#include "exercise/raster_exercise.h"
#include "raster/scan_convert_reference.h"

namespace cglab::exercise {
namespace {

constexpr int kMaxSide = 1024;

void check_triangle(StudentCalls& student, int width, int height, const raster::Triangle& t) {
  const StudentFrame frame =
      student_frame(width, height, student.call("scan_convert_triangle", scan_convert_arguments(width, height, t)));
  if (frame.overflow)
    throw CaseFailure{"scan_convert_triangle called set_pixel more than 4 times per pixel of the frame buffer"};
  if (const auto divergence = first_divergence(frame, t)) throw CaseFailure{divergence->message};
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
