// Vectors: Vec2, Vec3, Vec4 over float or double — the course's linear algebra (written homework,
// every lab), written by us as the spec requires (only matrix multiply, quaternion multiply and
// quaternion→angle-axis could have come from a library).
//
// Conventions for all of core/math (read once, hold everywhere):
//   * column vectors; a matrix transforms a point as M·p, and A·B applies B first;
//   * Mat4 is stored column-major, so .data() goes straight to glMultMatrixf / glLoadMatrixf and
//     back from glGetFloatv(GL_MODELVIEW_MATRIX); m(row, col) reads the mathematical element;
//   * right-handed frames; a positive angle turns counter-clockwise looking down the axis toward
//     the origin (the glRotatef convention);
//   * angles are radians inside the library; degrees appear only at the UI, in glRotatef calls and
//     in JSON (radians(), degrees() convert);
//   * quaternions are (w, x, y, z) with w the scalar part;
//   * X-Y-Z fixed angles mean R = Rz·Ry·Rx, X-Y-Z Euler angles R = Rx·Ry·Rz — rotation.h defines
//     these and the other rotation descriptions (angle-axis, exponential map) and converts between
//     them; rotation_repair.h measures and repairs drift.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace cglab {

template <typename T> constexpr T pi_v = T(3.141592653589793238462643383279502884L);
constexpr double pi = pi_v<double>;
template <typename T> constexpr T radians(T degrees) { return degrees * (pi_v<T> / T(180)); }
template <typename T> constexpr T degrees(T radians) { return radians * (T(180) / pi_v<T>); }

template <typename T> struct Vec2 {
  T x{}, y{};
  constexpr Vec2() = default;
  constexpr Vec2(T x_, T y_) : x(x_), y(y_) {}
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : y; }
  constexpr const T& operator[](std::size_t i) const { return i == 0 ? x : y; }
};

template <typename T> struct Vec3 {
  T x{}, y{}, z{};
  constexpr Vec3() = default;
  constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  constexpr explicit Vec3(T s) : x(s), y(s), z(s) {}
  template <typename U> constexpr explicit Vec3(const Vec3<U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](std::size_t i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

template <typename T> struct Vec4 {
  T x{}, y{}, z{}, w{};
  constexpr Vec4() = default;
  constexpr Vec4(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
  constexpr Vec4(const Vec3<T>& v, T w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
  constexpr Vec3<T> xyz() const { return {x, y, z}; }
  constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
  constexpr const T& operator[](std::size_t i) const { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
};

using Vec2f = Vec2<float>;
using Vec2d = Vec2<double>;
using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;
using Vec4f = Vec4<float>;
using Vec4d = Vec4<double>;

// Component-wise arithmetic, written once for all three sizes through a per-size "map".
#define CGLAB_VEC_OPS(V, MAP2, MAP2S)                                                              \
  template <typename T> constexpr V<T> operator+(const V<T>& a, const V<T>& b) { return MAP2(+); } \
  template <typename T> constexpr V<T> operator-(const V<T>& a, const V<T>& b) { return MAP2(-); } \
  template <typename T> constexpr V<T> operator*(const V<T>& a, const V<T>& b) { return MAP2(*); } \
  template <typename T> constexpr V<T> operator/(const V<T>& a, const V<T>& b) { return MAP2(/); } \
  template <typename T> constexpr V<T> operator*(const V<T>& a, T s) { return MAP2S(*); }          \
  template <typename T> constexpr V<T> operator*(T s, const V<T>& a) { return MAP2S(*); }          \
  template <typename T> constexpr V<T> operator/(const V<T>& a, T s) { return MAP2S(/); }          \
  template <typename T> constexpr V<T> operator-(const V<T>& a) { return a * T(-1); }              \
  template <typename T> constexpr V<T>& operator+=(V<T>& a, const V<T>& b) { return a = a + b; }   \
  template <typename T> constexpr V<T>& operator-=(V<T>& a, const V<T>& b) { return a = a - b; }   \
  template <typename T> constexpr V<T>& operator*=(V<T>& a, T s) { return a = a * s; }             \
  template <typename T> constexpr V<T>& operator/=(V<T>& a, T s) { return a = a / s; }

#define CGLAB_MAP2_2(op) \
  { a.x op b.x, a.y op b.y }
#define CGLAB_MAP2S_2(op) \
  { a.x op s, a.y op s }
#define CGLAB_MAP2_3(op) \
  { a.x op b.x, a.y op b.y, a.z op b.z }
#define CGLAB_MAP2S_3(op) \
  { a.x op s, a.y op s, a.z op s }
#define CGLAB_MAP2_4(op) \
  { a.x op b.x, a.y op b.y, a.z op b.z, a.w op b.w }
#define CGLAB_MAP2S_4(op) \
  { a.x op s, a.y op s, a.z op s, a.w op s }
CGLAB_VEC_OPS(Vec2, CGLAB_MAP2_2, CGLAB_MAP2S_2)
CGLAB_VEC_OPS(Vec3, CGLAB_MAP2_3, CGLAB_MAP2S_3)
CGLAB_VEC_OPS(Vec4, CGLAB_MAP2_4, CGLAB_MAP2S_4)
#undef CGLAB_VEC_OPS
#undef CGLAB_MAP2_2
#undef CGLAB_MAP2S_2
#undef CGLAB_MAP2_3
#undef CGLAB_MAP2S_3
#undef CGLAB_MAP2_4
#undef CGLAB_MAP2S_4

template <typename T> constexpr bool operator==(const Vec2<T>& a, const Vec2<T>& b) { return a.x == b.x && a.y == b.y; }
template <typename T> constexpr bool operator==(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
template <typename T> constexpr bool operator==(const Vec4<T>& a, const Vec4<T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

template <typename T> constexpr T dot(const Vec2<T>& a, const Vec2<T>& b) { return a.x * b.x + a.y * b.y; }
template <typename T> constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename T> constexpr T dot(const Vec4<T>& a, const Vec4<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

template <typename T> constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// 2D cross product (z of the 3D one): > 0 when b is counter-clockwise from a.
template <typename T> constexpr T cross(const Vec2<T>& a, const Vec2<T>& b) { return a.x * b.y - a.y * b.x; }

template <typename T> T max_abs_component(const Vec2<T>& v) { return std::max(std::abs(v.x), std::abs(v.y)); }
template <typename T> T max_abs_component(const Vec3<T>& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}
template <typename T> T max_abs_component(const Vec4<T>& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), std::abs(v.w)});
}

template <typename V> constexpr auto length_squared(const V& v) { return dot(v, v); }
// Euclidean length. The plain sqrt(v·v) is the fast path; only when v·v under- or overflows
// (components below ~1e-154 or above ~1e154 in double) is v rescaled by its largest component first,
// so e.g. length({1e-200, 0, 0}) is 1e-200, not 0.
template <typename V> auto length(const V& v) {
  const auto s = dot(v, v);
  using T = decltype(s);
  if (std::isnormal(s) && s < std::numeric_limits<T>::max()) return std::sqrt(s);
  const T m = max_abs_component(v);
  if (!(m > T(0)) || !std::isfinite(m)) return m;  // zero, inf or NaN: nothing to rescale
  const V u = v / m;
  return m * std::sqrt(dot(u, u));
}
template <typename V> auto distance(const V& a, const V& b) { return length(a - b); }

// Unit vector in the direction of v. A zero (or non-finite-length) vector has no direction: the
// result is the zero vector, so callers can test for it instead of propagating NaN.
template <typename V> V normalize(const V& v) {
  const auto len = length(v);
  using T = decltype(len);
  if (!(len > T(0)) || !std::isfinite(len)) return V{};
  if (len >= std::numeric_limits<T>::min() * T(1e4)) return v / len;
  // A vector near the denormal range: scale it up to a largest component of 1 first, so the
  // quotient keeps its digits.
  const V u = v / max_abs_component(v);
  return u / std::sqrt(dot(u, u));
}

template <typename V, typename T> constexpr V lerp(const V& a, const V& b, T t) { return a + (b - a) * t; }

template <typename T> constexpr Vec3<T> min(const Vec3<T>& a, const Vec3<T>& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
template <typename T> constexpr Vec3<T> max(const Vec3<T>& a, const Vec3<T>& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
template <typename T> bool is_finite(const Vec3<T>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace cglab
