// Test helper for the flight tests: element-wise matrix comparison with a readable failure, and
// the camera matrices written out from their definitions (docs/reference.md, "Flight") with explicit
// sines and cosines, independent of the library's rotation helpers.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/math/mat.h"

namespace cglab::flight_test {

inline ::testing::AssertionResult matrices_near(const Mat4d& a, const Mat4d& b, double tolerance) {
  double worst = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a(r, c) - b(r, c)));
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::string text = "max difference " + std::to_string(worst) + "\n";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) text += std::to_string(a(r, c)) + " ";
    text += "   |   ";
    for (int c = 0; c < 4; ++c) text += std::to_string(b(r, c)) + " ";
    text += "\n";
  }
  return ::testing::AssertionFailure() << text;
}

inline Mat4d rows(double a, double b, double c, double d, double e, double f, double g, double h, double i, double j,
                  double k, double l) {
  return Mat4d::from_rows({a, b, c, d}, {e, f, g, h}, {i, j, k, l}, {0, 0, 0, 1});
}
// Rotation about y by `deg` and about x by `deg`, straight from the right-hand rule.
inline Mat4d about_y(double deg) {
  const double t = deg * 3.14159265358979323846 / 180, c = std::cos(t), s = std::sin(t);
  return rows(c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0);
}
inline Mat4d about_x(double deg) {
  const double t = deg * 3.14159265358979323846 / 180, c = std::cos(t), s = std::sin(t);
  return rows(1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0);
}
inline Mat4d about_z(double deg) {
  const double t = deg * 3.14159265358979323846 / 180, c = std::cos(t), s = std::sin(t);
  return rows(c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0);
}
inline Mat4d moved(double x, double y, double z) { return rows(1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z); }
// C = Rd·Re·Td: azimuth about y, −elevation about x, distance along z.
inline Mat4d camera_c(double azimuth_deg, double elevation_deg, double distance) {
  return about_y(azimuth_deg) * about_x(-elevation_deg) * moved(0, 0, distance);
}
// Only the translation of a pose (the frame the non-rotating follow camera hangs from).
inline Mat4d position_only(const Mat4d& pose) { return moved(pose(0, 3), pose(1, 3), pose(2, 3)); }

}  // namespace cglab::flight_test
