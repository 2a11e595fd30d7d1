// Mat3 and Mat4: products, transpose, determinant, inverse, and the transforms every lab uses
// (translation, scale, rotations, glFrustum, gluLookAt, planar shadow projection).
// Conventions: see vec.h — column vectors, column-major storage, radians.
#pragma once

#include <array>

#include "core/math/vec.h"

namespace cglab {

template <typename T> struct Mat3 {
  std::array<T, 9> c{};  // column-major: element (row r, column k) is c[k * 3 + r]
  constexpr T& operator()(int r, int k) { return c[static_cast<std::size_t>(k * 3 + r)]; }
  constexpr const T& operator()(int r, int k) const { return c[static_cast<std::size_t>(k * 3 + r)]; }
  static constexpr Mat3 identity() {
    Mat3 m;
    m(0, 0) = m(1, 1) = m(2, 2) = T(1);
    return m;
  }
  // Rows given in reading order, so a literal in the source looks like the matrix on paper.
  static constexpr Mat3 from_rows(const Vec3<T>& r0, const Vec3<T>& r1, const Vec3<T>& r2) {
    Mat3 m;
    for (int k = 0; k < 3; ++k) {
      m(0, k) = r0[static_cast<std::size_t>(k)];
      m(1, k) = r1[static_cast<std::size_t>(k)];
      m(2, k) = r2[static_cast<std::size_t>(k)];
    }
    return m;
  }
  constexpr Vec3<T> column(int k) const { return {(*this)(0, k), (*this)(1, k), (*this)(2, k)}; }
  constexpr Vec3<T> row(int r) const { return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2)}; }
  constexpr void set_column(int k, const Vec3<T>& v) {
    (*this)(0, k) = v.x;
    (*this)(1, k) = v.y;
    (*this)(2, k) = v.z;
  }
  const T* data() const { return c.data(); }
};

template <typename T> struct Mat4 {
  std::array<T, 16> c{};  // column-major: element (row r, column k) is c[k * 4 + r]
  constexpr T& operator()(int r, int k) { return c[static_cast<std::size_t>(k * 4 + r)]; }
  constexpr const T& operator()(int r, int k) const { return c[static_cast<std::size_t>(k * 4 + r)]; }
  static constexpr Mat4 identity() {
    Mat4 m;
    m(0, 0) = m(1, 1) = m(2, 2) = m(3, 3) = T(1);
    return m;
  }
  static constexpr Mat4 from_rows(const Vec4<T>& r0, const Vec4<T>& r1, const Vec4<T>& r2, const Vec4<T>& r3) {
    Mat4 m;
    for (int k = 0; k < 4; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      m(0, k) = r0[kk];
      m(1, k) = r1[kk];
      m(2, k) = r2[kk];
      m(3, k) = r3[kk];
    }
    return m;
  }
  // The upper-left 3×3 (the linear part) placed in a Mat4 with no translation.
  static constexpr Mat4 from_linear(const Mat3<T>& l) {
    Mat4 m = identity();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m(r, k) = l(r, k);
    return m;
  }
  static Mat4 from_column_major(const T* p) {
    Mat4 m;
    for (std::size_t i = 0; i < 16; ++i) m.c[i] = p[i];
    return m;
  }
  constexpr Mat3<T> linear() const {
    Mat3<T> l;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) l(r, k) = (*this)(r, k);
    return l;
  }
  constexpr Vec4<T> column(int k) const { return {(*this)(0, k), (*this)(1, k), (*this)(2, k), (*this)(3, k)}; }
  constexpr Vec4<T> row(int r) const { return {(*this)(r, 0), (*this)(r, 1), (*this)(r, 2), (*this)(r, 3)}; }
  constexpr void set_column(int k, const Vec4<T>& v) {
    (*this)(0, k) = v.x;
    (*this)(1, k) = v.y;
    (*this)(2, k) = v.z;
    (*this)(3, k) = v.w;
  }
  constexpr Vec3<T> translation() const { return {(*this)(0, 3), (*this)(1, 3), (*this)(2, 3)}; }
  constexpr void set_translation(const Vec3<T>& t) {
    (*this)(0, 3) = t.x;
    (*this)(1, 3) = t.y;
    (*this)(2, 3) = t.z;
  }
  const T* data() const { return c.data(); }
  template <typename U> constexpr Mat4<U> cast() const {
    Mat4<U> m;
    for (std::size_t i = 0; i < 16; ++i) m.c[i] = static_cast<U>(c[i]);
    return m;
  }
};

using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;
using Mat4f = Mat4<float>;
using Mat4d = Mat4<double>;

template <typename T> constexpr bool operator==(const Mat3<T>& a, const Mat3<T>& b) { return a.c == b.c; }
template <typename T> constexpr bool operator==(const Mat4<T>& a, const Mat4<T>& b) { return a.c == b.c; }

// Entry-wise sums and scalings (for blends such as re-orthonormalisation's (X + X⁻ᵀ)/2).
template <typename T> constexpr Mat3<T> operator+(const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> m;
  for (std::size_t i = 0; i < 9; ++i) m.c[i] = a.c[i] + b.c[i];
  return m;
}
template <typename T> constexpr Mat3<T> operator-(const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> m;
  for (std::size_t i = 0; i < 9; ++i) m.c[i] = a.c[i] - b.c[i];
  return m;
}
template <typename T> constexpr Mat3<T> operator*(const Mat3<T>& a, T s) {
  Mat3<T> m;
  for (std::size_t i = 0; i < 9; ++i) m.c[i] = a.c[i] * s;
  return m;
}
template <typename T> constexpr Mat3<T> operator*(T s, const Mat3<T>& a) { return a * s; }

template <typename T> constexpr Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> m;
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) m(r, k) = a(r, 0) * b(0, k) + a(r, 1) * b(1, k) + a(r, 2) * b(2, k);
  return m;
}
template <typename T> constexpr Vec3<T> operator*(const Mat3<T>& a, const Vec3<T>& v) {
  return {a(0, 0) * v.x + a(0, 1) * v.y + a(0, 2) * v.z, a(1, 0) * v.x + a(1, 1) * v.y + a(1, 2) * v.z,
          a(2, 0) * v.x + a(2, 1) * v.y + a(2, 2) * v.z};
}

// Written as column combinations (result column k = A · b_k) so the compiler vectorises it.
template <typename T> constexpr Mat4<T> operator*(const Mat4<T>& a, const Mat4<T>& b) {
  Mat4<T> m;
  for (std::size_t k = 0; k < 4; ++k) {
    for (std::size_t r = 0; r < 4; ++r) {
      m.c[k * 4 + r] = a.c[r] * b.c[k * 4] + a.c[4 + r] * b.c[k * 4 + 1] + a.c[8 + r] * b.c[k * 4 + 2] +
                       a.c[12 + r] * b.c[k * 4 + 3];
    }
  }
  return m;
}
template <typename T> constexpr Vec4<T> operator*(const Mat4<T>& a, const Vec4<T>& v) {
  Vec4<T> out;
  for (std::size_t r = 0; r < 4; ++r) out[r] = a.c[r] * v.x + a.c[4 + r] * v.y + a.c[8 + r] * v.z + a.c[12 + r] * v.w;
  return out;
}
template <typename T> constexpr Mat4<T>& operator*=(Mat4<T>& a, const Mat4<T>& b) { return a = a * b; }
template <typename T> constexpr Mat3<T>& operator*=(Mat3<T>& a, const Mat3<T>& b) { return a = a * b; }

// Points carry w = 1 (translation applies), directions w = 0 (it does not).
template <typename T> constexpr Vec3<T> transform_point(const Mat4<T>& m, const Vec3<T>& p) {
  return (m * Vec4<T>(p, T(1))).xyz();
}
template <typename T> constexpr Vec3<T> transform_direction(const Mat4<T>& m, const Vec3<T>& d) {
  return (m * Vec4<T>(d, T(0))).xyz();
}

template <typename T> constexpr Mat3<T> transpose(const Mat3<T>& a) {
  Mat3<T> m;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m(r, k) = a(k, r);
  return m;
}
template <typename T> constexpr Mat4<T> transpose(const Mat4<T>& a) {
  Mat4<T> m;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m(r, k) = a(k, r);
  return m;
}

template <typename T> constexpr T determinant(const Mat3<T>& a) {
  return dot(a.column(0), cross(a.column(1), a.column(2)));
}
template <typename T> T determinant(const Mat4<T>& a);
// General inverse by cofactors. A singular matrix (|det| tiny relative to its scale) has none:
// *ok is set false and the identity is returned, so callers never see NaN.
template <typename T> Mat4<T> inverse(const Mat4<T>& a, bool* ok = nullptr);
template <typename T> Mat3<T> inverse(const Mat3<T>& a, bool* ok = nullptr);

// Inverse of a rigid transform [R t; 0 1] as [Rᵀ −Rᵀt; 0 1] — exact and cheap, valid only when the
// linear part is a rotation (the camera and helicopter poses).
template <typename T> constexpr Mat4<T> rigid_inverse(const Mat4<T>& a) {
  Mat4<T> m = Mat4<T>::identity();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m(r, k) = a(k, r);
  const Vec3<T> t = a.translation();
  m.set_translation(-(m.linear() * t));
  return m;
}

// Normals transform by the inverse transpose of the linear part (so they stay perpendicular to
// surfaces under non-uniform scale); for a rotation it is the rotation itself.
template <typename T> Mat3<T> normal_matrix(const Mat4<T>& m) { return transpose(inverse(m.linear())); }

template <typename T> constexpr Mat4<T> translation(const Vec3<T>& t) {
  Mat4<T> m = Mat4<T>::identity();
  m.set_translation(t);
  return m;
}
template <typename T> constexpr Mat4<T> scale(const Vec3<T>& s) {
  Mat4<T> m = Mat4<T>::identity();
  m(0, 0) = s.x;
  m(1, 1) = s.y;
  m(2, 2) = s.z;
  return m;
}

// Rotations by angle (radians) about the principal axes, as 3×3 and as 4×4.
template <typename T> Mat3<T> rotation3_x(T a) {
  const T c = std::cos(a), s = std::sin(a);
  return Mat3<T>::from_rows({1, 0, 0}, {0, c, -s}, {0, s, c});
}
template <typename T> Mat3<T> rotation3_y(T a) {
  const T c = std::cos(a), s = std::sin(a);
  return Mat3<T>::from_rows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
}
template <typename T> Mat3<T> rotation3_z(T a) {
  const T c = std::cos(a), s = std::sin(a);
  return Mat3<T>::from_rows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
}
// Rodrigues' formula about a unit-length axis (normalised here; a zero axis gives the identity).
template <typename T> Mat3<T> rotation3_axis_angle(const Vec3<T>& axis, T a) {
  const Vec3<T> u = normalize(axis);
  if (u == Vec3<T>{}) return Mat3<T>::identity();
  const T c = std::cos(a), s = std::sin(a), t = T(1) - c;
  return Mat3<T>::from_rows({t * u.x * u.x + c, t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y},
                            {t * u.x * u.y + s * u.z, t * u.y * u.y + c, t * u.y * u.z - s * u.x},
                            {t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c});
}
template <typename T> Mat4<T> rotation_x(T a) { return Mat4<T>::from_linear(rotation3_x(a)); }
template <typename T> Mat4<T> rotation_y(T a) { return Mat4<T>::from_linear(rotation3_y(a)); }
template <typename T> Mat4<T> rotation_z(T a) { return Mat4<T>::from_linear(rotation3_z(a)); }
template <typename T> Mat4<T> rotation_axis_angle(const Vec3<T>& axis, T a) {
  return Mat4<T>::from_linear(rotation3_axis_angle(axis, a));
}

// The matrix glFrustum(l, r, b, t, n, f) multiplies onto the current matrix.
template <typename T> constexpr Mat4<T> frustum(T l, T r, T b, T t, T n, T f) {
  return Mat4<T>::from_rows({2 * n / (r - l), 0, (r + l) / (r - l), 0}, {0, 2 * n / (t - b), (t + b) / (t - b), 0},
                            {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)}, {0, 0, -1, 0});
}
// The matrix gluPerspective(fovy, aspect, n, f) multiplies on (fovy in radians here): the
// symmetric frustum with top = n·tan(fovy/2), right = top·aspect.
template <typename T> Mat4<T> perspective(T fovy, T aspect, T n, T f) {
  const T t = n * std::tan(fovy / 2), r = t * aspect;
  return frustum(-r, r, -t, t, n, f);
}
// The matrix glOrtho(l, r, b, t, n, f) multiplies onto the current matrix.
template <typename T> constexpr Mat4<T> ortho(T l, T r, T b, T t, T n, T f) {
  return Mat4<T>::from_rows({2 / (r - l), 0, 0, -(r + l) / (r - l)}, {0, 2 / (t - b), 0, -(t + b) / (t - b)},
                            {0, 0, -2 / (f - n), -(f + n) / (f - n)}, {0, 0, 0, 1});
}
// The matrix gluLookAt(eye, center, up) multiplies onto the current matrix.
template <typename T> Mat4<T> look_at(const Vec3<T>& eye, const Vec3<T>& center, const Vec3<T>& up) {
  const Vec3<T> f = normalize(center - eye);
  const Vec3<T> s = normalize(cross(f, up));
  const Vec3<T> u = cross(s, f);
  Mat4<T> m = Mat4<T>::from_rows({s.x, s.y, s.z, 0}, {u.x, u.y, u.z, 0}, {-f.x, -f.y, -f.z, 0}, {0, 0, 0, 1});
  return m * translation(-eye);
}

// Planar shadow projection: projects every point from the point light at `light` onto the plane
// n·p = d. (p ↦ intersection of the line light→p with the plane.) Derivation: with the plane as
// P = (n, −d) and L = (light, 1), the matrix is (P·L)·I − L·Pᵀ.
template <typename T> constexpr Mat4<T> planar_shadow(const Vec3<T>& light, const Vec3<T>& n, T d) {
  const Vec4<T> plane{n.x, n.y, n.z, -d};
  const Vec4<T> l{light.x, light.y, light.z, T(1)};
  const T pl = dot(plane, l);
  Mat4<T> m;
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t k = 0; k < 4; ++k)
      m(static_cast<int>(r), static_cast<int>(k)) = (r == k ? pl : T(0)) - l[r] * plane[k];
  return m;
}

}  // namespace cglab

#include "core/math/mat_inverse.inl"
