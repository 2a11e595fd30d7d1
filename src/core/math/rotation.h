// Conversions between the six descriptions of a 3D rotation the course uses (written homework,
// question 7; Assignment 2's four helicopters): rotation matrix, X-Y-Z fixed angles, X-Y-Z Euler
// angles, angle-axis, exponential map and unit quaternion. Every description converts to and from
// the matrix and to and from the quaternion, so any pair converts through one of those two.
//
// Conventions (see vec.h for the general ones): angles in radians; a rotation by a positive angle
// about an axis turns counter-clockwise looking down the axis toward the origin; Rx, Ry, Rz are
// rotation3_x/y/z from mat.h.
//
//   X-Y-Z FIXED angles (x, y, z): rotate about the fixed world X axis by x, then about the fixed
//     world Y axis by y, then about the fixed world Z axis by z. Later rotations multiply on the
//     left:                R = Rz(z) · Ry(y) · Rx(x).
//   X-Y-Z EULER angles (x, y, z): rotate about X by x, then about the NEW (already rotated) Y axis
//     by y, then about the newest Z axis by z. Rotating axes multiply on the right:
//                          R = Rx(x) · Ry(y) · Rz(z).
//   (So Euler (x, y, z) is the inverse of fixed (−x, −y, −z); Craig's "Z-Y-X Euler = X-Y-Z fixed".)
//   Angle sets come back with y in [−π/2, π/2] and x, z in [−π, π]. At gimbal lock (y = ±π/2, where
//   only x − z or x + z is determined) z is set to 0 and x carries the whole turn.
//
//   ANGLE-AXIS (û, θ): Rodrigues' rotation about the unit axis û by θ; from a matrix or quaternion
//     θ comes back in [0, π] (axis (1, 0, 0) when θ = 0; at θ = π both ±û are correct).
//   EXPONENTIAL MAP v = θ·û (a 3-vector in radians): |v| is the angle, v/|v| the axis; v = 0 is the
//     identity. Conversions stay accurate as |v| → 0, where v/|v| cannot be formed.
//   QUATERNION q = (cos(θ/2), sin(θ/2)·û), unit length; q and −q are the same rotation and the
//     conversions here return the one with w ≥ 0.
//
// Function names, by direction (R a matrix, q a quaternion):
//   to_matrix3 / to_matrix4 (any description)     xyz_fixed_from_matrix(R)   xyz_euler_from_matrix(R)
//   to_quaternion (any description, R included)   axis_angle_from_matrix(R)  expmap_from_matrix(R)  from_matrix(R)
//   (quat.h) xyz_fixed_from_quaternion(q)  xyz_euler_from_quaternion(q)  to_axis_angle(q) (quat.h)  to_expmap(q)
//   to_expmap(AxisAngle)  to_axis_angle(ExpMap)   reparameterized(ExpMap)
#pragma once

#include <limits>

#include "core/math/mat.h"
#include "core/math/quat.h"

namespace cglab {

template <typename T> struct XyzFixed {
  T x{}, y{}, z{};  // angles about world X, then world Y, then world Z: R = Rz(z)·Ry(y)·Rx(x)
};
template <typename T> struct XyzEuler {
  T x{}, y{}, z{};  // angles about X, then new Y, then new Z: R = Rx(x)·Ry(y)·Rz(z)
};
template <typename T> struct ExpMap {
  Vec3<T> v;  // angle × unit axis
};

using XyzFixedd = XyzFixed<double>;
using XyzEulerd = XyzEuler<double>;
using ExpMapd = ExpMap<double>;
using AxisAngled = AxisAngle<double>;

// ---- to the matrix -------------------------------------------------------------------------------

template <typename T> Mat3<T> to_matrix3(const XyzFixed<T>& a) {
  return rotation3_z(a.z) * rotation3_y(a.y) * rotation3_x(a.x);
}
template <typename T> Mat3<T> to_matrix3(const XyzEuler<T>& a) {
  return rotation3_x(a.x) * rotation3_y(a.y) * rotation3_z(a.z);
}
template <typename T> Mat3<T> to_matrix3(const AxisAngle<T>& a) { return rotation3_axis_angle(a.axis, a.angle); }

// ---- to the quaternion ---------------------------------------------------------------------------

template <typename T> Quaternion<T> to_quaternion(const AxisAngle<T>& a) {
  return Quaternion<T>::from_axis_angle(a.axis, a.angle);
}
template <typename T> Quaternion<T> to_quaternion(const XyzFixed<T>& a) {
  return Quaternion<T>::from_axis_angle({0, 0, 1}, a.z) * Quaternion<T>::from_axis_angle({0, 1, 0}, a.y) *
         Quaternion<T>::from_axis_angle({1, 0, 0}, a.x);
}
template <typename T> Quaternion<T> to_quaternion(const XyzEuler<T>& a) {
  return Quaternion<T>::from_axis_angle({1, 0, 0}, a.x) * Quaternion<T>::from_axis_angle({0, 1, 0}, a.y) *
         Quaternion<T>::from_axis_angle({0, 0, 1}, a.z);
}
// q = (cos(θ/2), (sin(θ/2)/θ)·v) with θ = |v|. Below θ ≈ 1e-4 the ratio is taken from its series
// 1/2 − θ²/48 (the next term, θ⁴/3840, is below double rounding), so tiny maps lose nothing.
template <typename T> Quaternion<T> to_quaternion(const ExpMap<T>& e) {
  const T theta = length(e.v);
  const T half_sinc = theta < T(1e-4) ? T(0.5) - theta * theta / T(48) : std::sin(theta / 2) / theta;
  return {std::cos(theta / 2), e.v * half_sinc};
}
template <typename T> Quaternion<T> to_quaternion(const Mat3<T>& m) { return from_matrix(m); }

template <typename T> Mat3<T> to_matrix3(const ExpMap<T>& e) { return to_matrix3(to_quaternion(e)); }

template <typename T> Mat4<T> to_matrix4(const XyzFixed<T>& a) { return Mat4<T>::from_linear(to_matrix3(a)); }
template <typename T> Mat4<T> to_matrix4(const XyzEuler<T>& a) { return Mat4<T>::from_linear(to_matrix3(a)); }
template <typename T> Mat4<T> to_matrix4(const AxisAngle<T>& a) { return Mat4<T>::from_linear(to_matrix3(a)); }
template <typename T> Mat4<T> to_matrix4(const ExpMap<T>& e) { return Mat4<T>::from_linear(to_matrix3(e)); }

// ---- from the matrix -----------------------------------------------------------------------------

// X-Y-Z fixed angles of a rotation matrix. With cβ = cos y ≥ 0, the bottom row of
// R = Rz(z)Ry(y)Rx(x) is (−sin y, cβ sin x, cβ cos x), so x = atan2(r21, r22). Reading y and z off R
// directly would be ill-conditioned near the lock (both divide by cβ); instead x is removed exactly,
// M = R·Rx(−x) = Rz(z)·Ry(y) = [[cz cy, −sz, cz sy], [sz cy, cz, sz sy], [−sy, 0, cy]], and
// z = atan2(−m01, m11), y = atan2(−m20, m22) are well-conditioned for any x — so to_matrix3 of the
// result reproduces R to rounding even right next to gimbal lock.
template <typename T> XyzFixed<T> xyz_fixed_from_matrix(const Mat3<T>& r) {
  const T cos_y = std::hypot(r(2, 1), r(2, 2));
  const bool locked = !(cos_y > T(16) * std::numeric_limits<T>::epsilon());
  // At gimbal lock, sin y = ±1 (r20 = ∓1) and the rows 0–1 of columns 1–2 hold the rotation by
  // x ∓ z: r01 = ±sin(x ∓ z), r11 = cos(x ∓ z). Choosing z = 0 leaves x = atan2(±r01, r11); the
  // z this drops is O(cos y) < 16 eps.
  const T x = locked ? std::atan2(r(2, 0) < T(0) ? r(0, 1) : -r(0, 1), r(1, 1)) : std::atan2(r(2, 1), r(2, 2));
  const T cx = std::cos(x), sx = std::sin(x);
  const T m01 = cx * r(0, 1) - sx * r(0, 2), m11 = cx * r(1, 1) - sx * r(1, 2);
  const T m22 = std::max(sx * r(2, 1) + cx * r(2, 2), T(0));  // = cos y ≥ 0; max() only trims rounding at the lock
  return {x, std::atan2(-r(2, 0), m22), locked ? T(0) : std::atan2(-m01, m11)};
}

// Euler X-Y-Z (x, y, z) describes Rx(x)Ry(y)Rz(z) = (Rz(−z)Ry(−y)Rx(−x))ᵀ, the transpose of the
// fixed-angle matrix of (−x, −y, −z): one extraction serves both, lock convention (z = 0) included.
template <typename T> XyzEuler<T> xyz_euler_from_matrix(const Mat3<T>& r) {
  const XyzFixed<T> f = xyz_fixed_from_matrix(transpose(r));
  return {-f.x, -f.y, -f.z};
}

// Through the quaternion: Shepperd's pivot keeps the axis accurate at θ = π, where the
// antisymmetric part of R (the usual axis formula) vanishes.
template <typename T> AxisAngle<T> axis_angle_from_matrix(const Mat3<T>& r) { return to_axis_angle(from_matrix(r)); }

// ---- between angle-axis, exponential map and quaternion ------------------------------------------

template <typename T> ExpMap<T> to_expmap(const AxisAngle<T>& a) { return {normalize(a.axis) * a.angle}; }
template <typename T> AxisAngle<T> to_axis_angle(const ExpMap<T>& e) {
  const T theta = length(e.v);
  if (!(theta > T(0))) return {};
  return {e.v / theta, theta};
}
// v = 2·atan2(s, w)/s · (x, y, z) with s = |(x, y, z)|, for the w ≥ 0 representative (so |v| ≤ π).
// atan2(s, w)/s is accurate for tiny s; only s = 0 needs its limit 1/w.
template <typename T> ExpMap<T> to_expmap(const Quaternion<T>& q_in) {
  Quaternion<T> q = normalize(q_in);
  if (q.w < T(0)) q = -q;
  const T s = length(q.vector());
  const T ratio = s > T(0) ? T(2) * std::atan2(s, q.w) / s : T(2) / q.w;
  return {q.vector() * ratio};
}
template <typename T> ExpMap<T> expmap_from_matrix(const Mat3<T>& r) { return to_expmap(from_matrix(r)); }

// The same rotation with |v| ≤ π: a map of length θ > π equals one of length θ − 2π in the
// opposite direction (Grassia's reparameterisation, which keeps an animated map away from the
// singular shell |v| = 2π).
template <typename T> ExpMap<T> reparameterized(const ExpMap<T>& e) {
  const T theta = length(e.v);
  if (!(theta > pi_v<T>)) return e;
  const T turns = std::floor((theta + pi_v<T>) / (2 * pi_v<T>));  // whole turns to remove
  return {e.v * ((theta - turns * 2 * pi_v<T>) / theta)};
}

// ---- from the quaternion -------------------------------------------------------------------------

template <typename T> XyzFixed<T> xyz_fixed_from_quaternion(const Quaternion<T>& q) {
  return xyz_fixed_from_matrix(to_matrix3(normalize(q)));
}
template <typename T> XyzEuler<T> xyz_euler_from_quaternion(const Quaternion<T>& q) {
  return xyz_euler_from_matrix(to_matrix3(normalize(q)));
}

// ---- degrees, for the UI and JSON ----------------------------------------------------------------

template <typename T> Vec3<T> degrees(const XyzFixed<T>& a) { return {degrees(a.x), degrees(a.y), degrees(a.z)}; }
template <typename T> Vec3<T> degrees(const XyzEuler<T>& a) { return {degrees(a.x), degrees(a.y), degrees(a.z)}; }

}  // namespace cglab
