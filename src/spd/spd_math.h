// The vector arithmetic of SPD's libvec (Eric Haines' Standard Procedural Databases, SPD 3.14),
// on our own Vec/Mat types: the generators must print SPD's numbers to the last %g digit, and a
// coordinate that is 0 in SPD's files must be 0 here, not 1e-17 — so where SPD's formula rounds
// differently from core/math (the axis-angle rotation, a 3-term vector transform) it is redone in
// SPD's order of operations. SPD's matrices act on row vectors (p·M); ours on column vectors, so
// SPD's matrix M is our Mᵀ, and SPD's product "M1 then M2" (lib_matrix_multiply(r, M1, M2)) is our
// M2 · M1 — the same products summed in the same order.
#pragma once

#include <cmath>

#include "core/math/mat.h"

namespace cglab::spd {

// (SPD's PI, 3.141592653589793 in def.h, is the same double as core's pi, which the generators use.)

// Rotation by `angle` radians about a unit axis, with SPD's formula (x² + (1 − x²)·cos … ).
inline Mat4d spd_axis_rotation(const Vec3d& axis, double angle) {
  const double cosine = std::cos(angle), sine = std::sin(angle), one_minus_cosine = 1.0 - cosine;
  Mat4d m = Mat4d::identity();
  // m(r, k) holds SPD's mx[k][r].
  m(0, 0) = axis.x * axis.x + (1.0 - axis.x * axis.x) * cosine;
  m(1, 0) = axis.x * axis.y * one_minus_cosine + axis.z * sine;
  m(2, 0) = axis.x * axis.z * one_minus_cosine - axis.y * sine;
  m(0, 1) = axis.x * axis.y * one_minus_cosine - axis.z * sine;
  m(1, 1) = axis.y * axis.y + (1.0 - axis.y * axis.y) * cosine;
  m(2, 1) = axis.y * axis.z * one_minus_cosine + axis.x * sine;
  m(0, 2) = axis.x * axis.z * one_minus_cosine + axis.y * sine;
  m(1, 2) = axis.y * axis.z * one_minus_cosine - axis.x * sine;
  m(2, 2) = axis.z * axis.z + (1.0 - axis.z * axis.z) * cosine;
  return m;
}

// The linear part only, three products summed (no "+ 0·translation", which would turn −0 into 0).
inline Vec3d spd_transform_vector(const Mat4d& m, const Vec3d& v) {
  return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
          m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

}  // namespace cglab::spd
