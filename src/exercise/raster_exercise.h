// Assignment 1's exercise on both sides of the child process (docs/exercises.md): the arguments
// of scan_convert_triangle, the student's frame buffer from its answer, and the first place —
// bottom to top, scan line by scan line — where it departs from cglab's scan conversion (coverage
// exact: ⌈xL⌉ … ⌊xR⌋; colours within one level). The grader reports it; the raster lab marks it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"

namespace cglab::exercise {

std::vector<double> scan_convert_arguments(int width, int height, const raster::Triangle& triangle);

// What one call of the student's scan_convert_triangle set: per pixel whether it was set and the
// last colour set there (levels, unrounded).
struct StudentFrame {
  int width = 0, height = 0;
  std::vector<char> covered;
  std::vector<double> color;  // 3 per pixel
  bool overflow = false;      // set_pixel called more than 4 times per pixel
  bool set(int x, int y) const { return covered[std::size_t(y) * std::size_t(width) + std::size_t(x)] != 0; }
  // The colour as the frame buffer stores it (rounded, clamped to 0 … 255).
  raster::Rgb8 pixel(int x, int y) const;
};
StudentFrame student_frame(int width, int height, const std::vector<double>& answer);

struct RasterDivergence {
  int x = 0, y = 0;     // the pixel
  std::string message;  // "scan line y=12 covers x=3..9, the rule gives 4..9: ceil(xL)=ceil(3.2)=4"
};
std::optional<RasterDivergence> first_divergence(const StudentFrame& student, const raster::Triangle& triangle);

}  // namespace cglab::exercise
