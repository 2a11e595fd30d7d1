// Drift of stored rotations and its repair (Assignment 2's last hint: after many incremental
// rotations round-off makes a stored matrix slightly non-orthonormal and a stored quaternion
// slightly non-unit). Measures say how far they have wandered; the repairs pull them back.
// Conventions: see vec.h.
#pragma once

#include <limits>

#include "core/math/mat.h"
#include "core/math/quat.h"

namespace cglab {

// Largest |(RᵀR − I)ᵢⱼ|: 0 for an exact rotation (or reflection), about 1e-16 per operation in
// double. For R = Q(I + E) with E small this is about 2·max|sym(E)|, the first-order stretch.
template <typename T> T orthonormality_error(const Mat3<T>& r) {
  const Mat3<T> g = transpose(r) * r;
  T worst = T(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(g(i, j) - (i == j ? T(1) : T(0))));
  return worst;
}
// The linear part of a rigid transform, plus the bottom row's distance from (0, 0, 0, 1).
template <typename T> T orthonormality_error(const Mat4<T>& m) {
  T worst = orthonormality_error(m.linear());
  for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(m(3, k) - (k == 3 ? T(1) : T(0))));
  return worst;
}

// |‖q‖ − 1|: 0 for an exact unit quaternion.
template <typename T> T unit_error(const Quaternion<T>& q) { return std::abs(norm(q) - T(1)); }

// The classic repair: keep the x column's direction, make y orthogonal to it, z = x × y. Cheap and
// always a proper rotation, but biased toward x (the correction is not spread over the columns).
// y is projected twice ("twice is enough", Kahan–Parlett): one pass leaves a residual x component
// of eps/sin(angle between x and y), the second brings it to eps. Degenerate input (x and y
// parallel or zero) has no answer; the identity is returned.
template <typename T> Mat3<T> gram_schmidt_orthonormalized(const Mat3<T>& m) {
  const Vec3<T> x = normalize(m.column(0));
  const Vec3<T> y1 = m.column(1) - x * dot(x, m.column(1));
  const Vec3<T> y = normalize(y1 - x * dot(x, y1));
  const Vec3<T> z = cross(x, y);
  if (!(length_squared(z) > T(0.5))) return Mat3<T>::identity();
  Mat3<T> r;
  r.set_column(0, x);
  r.set_column(1, y);
  r.set_column(2, z);
  return r;
}

// The rotation nearest to m in the Frobenius norm: the orthogonal factor of the polar decomposition
// m = Q·S, found by Newton's iteration X ← (X + X⁻ᵀ)/2 (Higham 1986), which converges quadratically;
// a drifted rotation (error 1e-6) needs two or three steps. Unbiased: every column is corrected.
// When det m ≤ 0 the polar factor is a reflection, not a rotation — then m is nowhere near a
// rotation and the Gram–Schmidt result is returned instead.
template <typename T> Mat3<T> nearest_rotation(const Mat3<T>& m) {
  if (!(determinant(m) > T(0))) return gram_schmidt_orthonormalized(m);
  Mat3<T> x = m;
  for (int iteration = 0; iteration < 50; ++iteration) {
    bool ok = false;
    const Mat3<T> inv_t = transpose(inverse(x, &ok));
    if (!ok) return gram_schmidt_orthonormalized(m);
    const Mat3<T> next = (x + inv_t) * T(0.5);
    T change = T(0);
    for (std::size_t i = 0; i < 9; ++i) change = std::max(change, std::abs(next.c[i] - x.c[i]));
    x = next;
    if (change <= T(4) * std::numeric_limits<T>::epsilon()) break;
  }
  return x;
}

// A drifted rigid transform [R t; 0 1] made exact: R replaced by its nearest rotation, t kept, the
// bottom row reset to (0, 0, 0, 1).
template <typename T> Mat4<T> reorthonormalized(const Mat4<T>& m) {
  Mat4<T> r = Mat4<T>::from_linear(nearest_rotation(m.linear()));
  r.set_translation(m.translation());
  return r;
}

// A drifted quaternion made unit again (normalize(), under the name the hint uses).
template <typename T> Quaternion<T> renormalized(const Quaternion<T>& q) { return normalize(q); }

}  // namespace cglab
