// Test support for core/math: random inputs and conversions to the independent oracles (Eigen and
// GLM, used only in tests) so each test compares our result with theirs element by element.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <glm/glm.hpp>

#include "core/math/mat.h"
#include "core/math/quat.h"
#include "core/rng.h"

namespace cglab::test {

inline Eigen::Matrix4d to_eigen(const Mat4d& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) e(r, k) = m(r, k);
  return e;
}
inline Eigen::Matrix3d to_eigen(const Mat3d& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) e(r, k) = m(r, k);
  return e;
}
inline Eigen::Vector3d to_eigen(const Vec3d& v) { return {v.x, v.y, v.z}; }
inline Eigen::Vector4d to_eigen(const Vec4d& v) { return {v.x, v.y, v.z, v.w}; }
inline Eigen::Quaterniond to_eigen(const Quatd& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline Quatd from_eigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

inline glm::dmat4 to_glm(const Mat4d& m) {
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) g[k][r] = m(r, k);
  return g;
}
// glm::dmat4 is column-major with m[col][row], like our storage.
inline Mat4d from_glm(const glm::dmat4& g) {
  Mat4d m;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m(r, k) = g[k][r];
  return m;
}

// Largest absolute element difference — the one error measure every comparison below uses.
template <typename A, typename B> double max_abs_diff(const A& ours, const B& eigen, int rows, int cols) {
  double worst = 0;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) worst = std::max(worst, std::abs(ours(r, k) - eigen(r, k)));
  return worst;
}
inline double max_abs_diff(const Mat4d& a, const Eigen::Matrix4d& e) { return max_abs_diff(a, e, 4, 4); }
inline double max_abs_diff(const Mat3d& a, const Eigen::Matrix3d& e) { return max_abs_diff(a, e, 3, 3); }
inline double max_abs_diff(const Mat4d& a, const Mat4d& b) { return max_abs_diff(a, b, 4, 4); }
inline double max_abs_diff(const Mat3d& a, const Mat3d& b) { return max_abs_diff(a, b, 3, 3); }
inline double max_abs_diff(const Vec3d& a, const Vec3d& b) { return max_abs_component(a - b); }
inline double max_abs_diff(const Vec3d& a, const Eigen::Vector3d& b) {
  return max_abs_diff(a, Vec3d(b.x(), b.y(), b.z()));
}
// q and −q are the same rotation: the distance to the nearer of the two.
inline double rotation_distance(const Quatd& a, const Quatd& b) {
  const Vec4d va{a.w, a.x, a.y, a.z}, vb{b.w, b.x, b.y, b.z};
  return std::min(max_abs_component(va - vb), max_abs_component(va + vb));
}

class RandomInputs {
 public:
  explicit RandomInputs(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return rng_.uniform(lo, hi); }
  Vec3d vec3(double lo = -1, double hi = 1) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  Vec4d vec4(double lo = -1, double hi = 1) {
    return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)};
  }
  // A direction uniform on the sphere (rejection from the cube).
  Vec3d unit_vec3() {
    for (;;) {
      const Vec3d v = vec3();
      const double l2 = length_squared(v);
      if (l2 > 1e-4 && l2 <= 1) return v / std::sqrt(l2);
    }
  }
  Mat4d mat4(double lo = -10, double hi = 10) {
    Mat4d m;
    for (auto& x : m.c) x = uniform(lo, hi);
    return m;
  }
  Mat3d mat3(double lo = -10, double hi = 10) {
    Mat3d m;
    for (auto& x : m.c) x = uniform(lo, hi);
    return m;
  }
  Quatd unit_quaternion() {
    for (;;) {
      const Vec4d v = vec4();
      const double l2 = length_squared(v);
      if (l2 > 1e-4 && l2 <= 1) {
        const Vec4d u = v / std::sqrt(l2);
        return {u.x, u.y, u.z, u.w};
      }
    }
  }

 private:
  Rng rng_;
};

}  // namespace cglab::test
