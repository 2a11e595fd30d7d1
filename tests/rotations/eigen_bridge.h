// Test helper: our core/math types as Eigen matrices, so results can be compared with the
// independent Eigen reference (reference_rotations.h) and with matrices read back from GL or JSON.
#pragma once

#include <Eigen/Core>

#include "core/math/mat.h"

namespace cglab::rotations::test_support {

inline Eigen::Matrix4d to_eigen(const Mat4d& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m(r, c);
  return e;
}
inline Eigen::Matrix3d to_eigen(const Mat3d& m) { return to_eigen(Mat4d::from_linear(m)).topLeftCorner<3, 3>(); }
inline Eigen::Vector3d to_eigen(const Vec3d& v) { return {v.x, v.y, v.z}; }

// Largest absolute element difference.
template <typename A, typename B> double max_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace cglab::rotations::test_support
