// Quaternion (w, x, y, z): products, conjugate, normalisation, rotation of vectors, and the
// conversions to and from angle-axis and rotation matrices that Lab 2's fourth helicopter needs.
// Conventions: see vec.h. A unit quaternion q rotates v as q·(0,v)·q*; q1·q2 applies q2 first.
#pragma once

#include "core/math/mat.h"

namespace cglab {

template <typename T> struct Quaternion {
  T w{1}, x{}, y{}, z{};
  constexpr Quaternion() = default;
  constexpr Quaternion(T w_, T x_, T y_, T z_) : w(w_), x(x_), y(y_), z(z_) {}
  constexpr Quaternion(T w_, const Vec3<T>& v) : w(w_), x(v.x), y(v.y), z(v.z) {}
  constexpr Vec3<T> vector() const { return {x, y, z}; }
  static constexpr Quaternion identity() { return {}; }
  // The formula from lecture: q = (cos(θ/2), sin(θ/2)·û). A zero axis names no rotation: the
  // identity (a bare cos(θ/2) would not be a unit quaternion).
  static Quaternion from_axis_angle(const Vec3<T>& axis, T angle) {
    const Vec3<T> u = normalize(axis);
    if (u == Vec3<T>{}) return identity();
    return {std::cos(angle / 2), u * std::sin(angle / 2)};
  }
};

using Quatf = Quaternion<float>;
using Quatd = Quaternion<double>;

template <typename T> constexpr bool operator==(const Quaternion<T>& a, const Quaternion<T>& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}
template <typename T> constexpr Quaternion<T> operator*(const Quaternion<T>& a, const Quaternion<T>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <typename T> constexpr Quaternion<T> operator*(const Quaternion<T>& a, T s) {
  return {a.w * s, a.x * s, a.y * s, a.z * s};
}
template <typename T> constexpr Quaternion<T> operator+(const Quaternion<T>& a, const Quaternion<T>& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <typename T> constexpr Quaternion<T> operator*(T s, const Quaternion<T>& a) { return a * s; }
template <typename T> constexpr Quaternion<T> operator-(const Quaternion<T>& a, const Quaternion<T>& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <typename T> constexpr Quaternion<T> operator-(const Quaternion<T>& a) { return {-a.w, -a.x, -a.y, -a.z}; }
template <typename T> constexpr T dot(const Quaternion<T>& a, const Quaternion<T>& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T> constexpr Quaternion<T> conjugate(const Quaternion<T>& q) { return {q.w, -q.x, -q.y, -q.z}; }
template <typename T> T norm(const Quaternion<T>& q) { return std::sqrt(dot(q, q)); }
// A zero quaternion has no direction; normalising it yields the identity rotation.
template <typename T> Quaternion<T> normalize(const Quaternion<T>& q) {
  const T n = norm(q);
  if (!(n > T(0)) || !std::isfinite(n)) return Quaternion<T>::identity();
  return q * (T(1) / n);
}
template <typename T> Quaternion<T> inverse(const Quaternion<T>& q) {
  const T n2 = dot(q, q);
  if (!(n2 > T(0))) return Quaternion<T>::identity();
  return conjugate(q) * (T(1) / n2);
}

// Spherical linear interpolation of unit quaternions along the shorter arc: q1 is negated when
// q0·q1 < 0 (q and −q are the same rotation), so the result turns by the smaller angle at constant
// angular speed; t = 0 gives q0, t = 1 gives ±q1. The angle between them on the unit sphere is taken
// as φ = 2·atan2(|q0 − q1|, |q0 + q1|), accurate for every φ (acos(q0·q1) loses half its digits
// near 0), so the sine weights need no lerp fallback except at φ = 0 exactly.
template <typename T> Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1_in, T t) {
  const Quaternion<T> q1 = dot(q0, q1_in) < T(0) ? -q1_in : q1_in;
  const T phi = T(2) * std::atan2(norm(q0 - q1), norm(q0 + q1));
  const T s = std::sin(phi);
  if (!(s > T(0))) return q0;
  return q0 * (std::sin((T(1) - t) * phi) / s) + q1 * (std::sin(t * phi) / s);
}

// v' = q v q* for unit q, in the expanded form v + 2w(u×v) + 2u×(u×v).
template <typename T> constexpr Vec3<T> rotate(const Quaternion<T>& q, const Vec3<T>& v) {
  const Vec3<T> u = q.vector();
  const Vec3<T> t = cross(u, v) * T(2);
  return v + t * q.w + cross(u, t);
}

// Rotation matrix of a unit quaternion.
template <typename T> constexpr Mat3<T> to_matrix3(const Quaternion<T>& q) {
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  return Mat3<T>::from_rows({1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                            {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                            {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
}
template <typename T> constexpr Mat4<T> to_matrix4(const Quaternion<T>& q) {
  return Mat4<T>::from_linear(to_matrix3(q));
}

// Angle-axis of a unit quaternion: angle in [0, π] after choosing the w ≥ 0 representative, axis
// unit. At angle 0 the axis is arbitrary; (1, 0, 0) is returned. atan2 keeps it accurate near 0
// and π, where acos(w) loses digits.
template <typename T> struct AxisAngle {
  Vec3<T> axis{1, 0, 0};
  T angle{0};
};
template <typename T> AxisAngle<T> to_axis_angle(const Quaternion<T>& q_in) {
  Quaternion<T> q = normalize(q_in);
  if (q.w < 0) q = -q;
  const T s = length(q.vector());
  AxisAngle<T> r;
  if (s > T(0)) {
    r.axis = q.vector() / s;
    r.angle = T(2) * std::atan2(s, q.w);
  }
  return r;
}

// Rotation matrix → unit quaternion (Shepperd's method: pivot on the largest diagonal term so the
// square root is never of a small number). Assumes an orthonormal input.
template <typename T> Quaternion<T> from_matrix(const Mat3<T>& m) {
  const T tr = m(0, 0) + m(1, 1) + m(2, 2);
  Quaternion<T> q;
  if (tr >= m(0, 0) && tr >= m(1, 1) && tr >= m(2, 2)) {
    const T s = std::sqrt(T(1) + tr) * T(2);
    q = {s / 4, (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s, (m(1, 0) - m(0, 1)) / s};
  } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const T s = std::sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2)) * T(2);
    q = {(m(2, 1) - m(1, 2)) / s, s / 4, (m(0, 1) + m(1, 0)) / s, (m(0, 2) + m(2, 0)) / s};
  } else if (m(1, 1) >= m(2, 2)) {
    const T s = std::sqrt(T(1) + m(1, 1) - m(0, 0) - m(2, 2)) * T(2);
    q = {(m(0, 2) - m(2, 0)) / s, (m(0, 1) + m(1, 0)) / s, s / 4, (m(1, 2) + m(2, 1)) / s};
  } else {
    const T s = std::sqrt(T(1) + m(2, 2) - m(0, 0) - m(1, 1)) * T(2);
    q = {(m(1, 0) - m(0, 1)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s, s / 4};
  }
  if (q.w < 0) q = -q;
  return normalize(q);
}

}  // namespace cglab
