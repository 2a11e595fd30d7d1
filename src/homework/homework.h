// The written homework (spec: "CMPS 415/515, Written Homework", questions 1–9), solved with the
// project's own math library. solve() computes every quantity at run time from the three vertices;
// homework_report.h turns the result into the worked text and the JSON of `cglab homework`.
#pragma once

#include <array>

#include "core/math/mat.h"
#include "core/math/quat.h"
#include "core/math/rotation.h"

namespace cglab::homework {

using Points = std::array<Vec3d, 3>;

// Questions 1–9 (question 7's parts a–e are one question).
inline constexpr std::size_t kQuestionCount = 9;

// P0 = (8, 3, 3), P1 = (20, 3, −3), P2 = (8, 12, 3), as the homework gives them.
Points homework_triangle();

// Which way "toward the reader" is. The homework's figure is not available; the conventional
// figure (and OpenGL's default view) has x to the right, y up and z out of the page toward the
// reader, so the reader looks along −z and "toward the reader" is +z.
inline constexpr Vec3d toward_reader{0, 0, 1};

struct Solution {
  Points p;  // P0, P1, P2

  // 1) edge vectors and their lengths
  Vec3d vA, vB;  // P1 − P0, P2 − P0
  double len_vA = 0, len_vB = 0;
  double len2_vA = 0, len2_vB = 0;  // squared lengths: the exact radicands, sqrt(len2) = len

  // 2) the normal toward the reader: whichever of vA×vB and vB×vA has a positive component along
  //    toward_reader. The z of vA×vB is also the 2D cross product of the edges seen by the reader,
  //    > 0 exactly when P0 → P1 → P2 runs counter-clockwise on the page (right-hand rule).
  Vec3d vA_cross_vB;
  bool n_is_vA_cross_vB = true;
  Vec3d n;

  // 3) perpendicularity
  double dot_n_vA = 0, dot_n_vB = 0;

  // 4) unit vectors
  double len_n = 0, len2_n = 0;
  Vec3d n_unit, vA_unit, vB_unit;

  // 5–6) translation taking P1 to the origin, and the translated points
  Mat4d T;
  Points translated;

  // 7) the rotation laying the translated bottom edge P0'–P1' on the z axis. P1' is the origin and
  //    P0' = (x, 0, z) lies in the y = 0 plane, so a rotation about y suffices (any other axis would
  //    lift P0' out of the plane first). Ry(θ) turns +z toward +x, so P0' at angle atan2(x, z) from
  //    +z reaches +z for θ = atan2(−x, z): the smallest such turn, sending P0' to the POSITIVE z
  //    axis. (θ − 180° would send it to the negative z axis instead; θ ± 360° are the same turn.)
  double edge_tangent = 0;       // −x / z of P0': θ = atan(edge_tangent) when z > 0
  double angle = 0;              // θ, radians, about +y
  double alternative_angle = 0;  // θ − π (or θ + π), the turn to the negative z axis
  Mat4d R;                       // a) homogeneous rotation
  XyzFixedd xyz_fixed;           // b) read back from R
  AxisAngled axis_angle;         // c) read back from R
  ExpMapd expmap;                // d) read back from R
  Quatd quaternion;              // e) read back from R

  // 8) R applied to the translated points: R·T·P
  Points rotated;
  // 9) rotation applied BEFORE the translation: T·R·P (R turns about the world origin, not P1)
  Points rotate_then_translate;
};

// Throws cglab::Error when the points do not fit the homework's premise (a degenerate triangle,
// or P0 and P1 at different heights so that the bottom edge cannot be turned onto z about y).
Solution solve(const Points& p = homework_triangle());

}  // namespace cglab::homework
