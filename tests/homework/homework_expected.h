// Hand-derived answers of the written homework (independent of the code) and the checks of the
// contract JSON against them, shared by the library tests and the CLI tests:
//   vA = (12, 0, −6), |vA| = √180; vB = (0, 9, 0), |vB| = 9; n = vA × vB = (54, 0, 108) (z > 0, toward
//   the reader); n̂ = (1, 0, 2)/√5, v̂A = (2, 0, −1)/√5; T = translate(−20, −3, 3); P0' = (−12, 0, 6),
//   P1' = 0, P2' = (−12, 9, 6); Ry(θ) with tan θ = 12/6 = 2, cos θ = 1/√5, sin θ = 2/√5, which sends
//   P0' to (0, 0, 6√5); q = (cos θ/2, 0, sin θ/2, 0) with cos θ/2 = √((1 + 1/√5)/2);
//   T·R·P0 = (14/√5 − 20, 0, 3 − 13/√5), T·R·P1 = (14/√5 − 20, 0, 3 − 43/√5), T·R·P2 = (14/√5 − 20, 9, 3 − 13/√5).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "homework/homework.h"

namespace cglab::homework::test {

inline const double r5 = std::sqrt(5.0);
inline const double theta = std::atan(2.0);

struct Expected {
  Vec3d vA{12, 0, -6}, vB{0, 9, 0};
  double len_vA = std::sqrt(180.0), len_vB = 9;
  Vec3d n{54, 0, 108};
  Vec3d n_unit{1 / r5, 0, 2 / r5}, vA_unit{2 / r5, 0, -1 / r5}, vB_unit{0, 1, 0};
  Mat4d T = Mat4d::from_rows({1, 0, 0, -20}, {0, 1, 0, -3}, {0, 0, 1, 3}, {0, 0, 0, 1});
  Points translated{Vec3d(-12, 0, 6), Vec3d(0, 0, 0), Vec3d(-12, 9, 6)};
  Mat4d R = Mat4d::from_rows({1 / r5, 0, 2 / r5, 0}, {0, 1, 0, 0}, {-2 / r5, 0, 1 / r5, 0}, {0, 0, 0, 1});
  double angle_deg = theta * 180 / 3.14159265358979323846;
  Quatd q{std::sqrt((1 + 1 / r5) / 2), 0, std::sqrt((1 - 1 / r5) / 2), 0};
  Points rotated{Vec3d(0, 0, 6 * r5), Vec3d(0, 0, 0), Vec3d(0, 9, 6 * r5)};
  Points rotate_then_translate{Vec3d(14 / r5 - 20, 0, 3 - 13 / r5), Vec3d(14 / r5 - 20, 0, 3 - 43 / r5),
                               Vec3d(14 / r5 - 20, 9, 3 - 13 / r5)};
};

inline constexpr double tol = 1e-12;

inline void expect_vec(const Vec3d& got, const Vec3d& want, const char* what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

// Parses `text` and checks it has exactly the contract's keys with the values above.
void check_contract_json(const std::string& text);

}  // namespace cglab::homework::test
