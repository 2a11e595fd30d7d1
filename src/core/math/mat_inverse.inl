// Determinant and general inverse of Mat3/Mat4 by cofactor expansion (included by mat.h).
#pragma once

#include <limits>

namespace cglab {

// The 2×2 sub-determinants of the top two and bottom two rows (Laplace expansion). The formulas
// index the flat array as a[i][j] = m[4i + j]; since inverse(Aᵀ) = inverse(A)ᵀ they hold for
// column-major storage unchanged.
template <typename T> struct Mat4Minors {
  T s0, s1, s2, s3, s4, s5, c0, c1, c2, c3, c4, c5;
  explicit Mat4Minors(const T* m) {
    auto a = [m](int i, int j) { return m[4 * i + j]; };
    s0 = a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1);
    s1 = a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2);
    s2 = a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3);
    s3 = a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2);
    s4 = a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3);
    s5 = a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3);
    c5 = a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3);
    c4 = a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3);
    c3 = a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2);
    c2 = a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3);
    c1 = a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2);
    c0 = a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1);
  }
  T determinant() const { return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0; }
};

template <typename T> T determinant(const Mat4<T>& a) { return Mat4Minors<T>(a.c.data()).determinant(); }

// Whether det is far enough from 0 to divide by. Hadamard's inequality bounds |det| by the product
// of the column lengths (equality for orthogonal columns), so |det| / Π‖column‖ in [0, 1] measures
// how close the columns are to dependent, independent of the scale of each column: diag(1e6, 1, 1e-6)
// is as invertible as the identity, while a matrix with two nearly parallel columns is not. (An
// earlier test compared det with the mean entry to the 4th power and refused such diagonal scalings.)
template <typename T> bool determinant_is_usable(T det, T column_length_product) {
  return std::isfinite(det) && det != T(0) && std::isfinite(column_length_product) &&
         std::abs(det) > column_length_product * T(64) * std::numeric_limits<T>::epsilon();
}

template <typename T> Mat4<T> inverse(const Mat4<T>& a, bool* ok) {
  const T* m = a.c.data();
  const Mat4Minors<T> k(m);
  const T det = k.determinant();
  const T column_product = length(a.column(0)) * length(a.column(1)) * length(a.column(2)) * length(a.column(3));
  const bool invertible = determinant_is_usable(det, column_product);
  if (ok) *ok = invertible;
  if (!invertible) return Mat4<T>::identity();
  const T inv = T(1) / det;
  auto x = [m](int i, int j) { return m[4 * i + j]; };
  Mat4<T> result;
  T* o = result.c.data();
  auto b = [o](int i, int j) -> T& { return o[4 * i + j]; };
  b(0, 0) = (x(1, 1) * k.c5 - x(1, 2) * k.c4 + x(1, 3) * k.c3) * inv;
  b(0, 1) = (-x(0, 1) * k.c5 + x(0, 2) * k.c4 - x(0, 3) * k.c3) * inv;
  b(0, 2) = (x(3, 1) * k.s5 - x(3, 2) * k.s4 + x(3, 3) * k.s3) * inv;
  b(0, 3) = (-x(2, 1) * k.s5 + x(2, 2) * k.s4 - x(2, 3) * k.s3) * inv;
  b(1, 0) = (-x(1, 0) * k.c5 + x(1, 2) * k.c2 - x(1, 3) * k.c1) * inv;
  b(1, 1) = (x(0, 0) * k.c5 - x(0, 2) * k.c2 + x(0, 3) * k.c1) * inv;
  b(1, 2) = (-x(3, 0) * k.s5 + x(3, 2) * k.s2 - x(3, 3) * k.s1) * inv;
  b(1, 3) = (x(2, 0) * k.s5 - x(2, 2) * k.s2 + x(2, 3) * k.s1) * inv;
  b(2, 0) = (x(1, 0) * k.c4 - x(1, 1) * k.c2 + x(1, 3) * k.c0) * inv;
  b(2, 1) = (-x(0, 0) * k.c4 + x(0, 1) * k.c2 - x(0, 3) * k.c0) * inv;
  b(2, 2) = (x(3, 0) * k.s4 - x(3, 1) * k.s2 + x(3, 3) * k.s0) * inv;
  b(2, 3) = (-x(2, 0) * k.s4 + x(2, 1) * k.s2 - x(2, 3) * k.s0) * inv;
  b(3, 0) = (-x(1, 0) * k.c3 + x(1, 1) * k.c1 - x(1, 2) * k.c0) * inv;
  b(3, 1) = (x(0, 0) * k.c3 - x(0, 1) * k.c1 + x(0, 2) * k.c0) * inv;
  b(3, 2) = (-x(3, 0) * k.s3 + x(3, 1) * k.s1 - x(3, 2) * k.s0) * inv;
  b(3, 3) = (x(2, 0) * k.s3 - x(2, 1) * k.s1 + x(2, 2) * k.s0) * inv;
  return result;
}

template <typename T> Mat3<T> inverse(const Mat3<T>& a, bool* ok) {
  const Vec3<T> c0 = a.column(0), c1 = a.column(1), c2 = a.column(2);
  const Vec3<T> r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
  const T det = dot(c0, r0);
  const bool invertible = determinant_is_usable(det, length(c0) * length(c1) * length(c2));
  if (ok) *ok = invertible;
  if (!invertible) return Mat3<T>::identity();
  return Mat3<T>::from_rows(r0 / det, r1 / det, r2 / det);
}

}  // namespace cglab
