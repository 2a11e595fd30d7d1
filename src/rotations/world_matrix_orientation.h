// Helicopter 3 of Assignment 2: stored 4×4 orientation M, every input rotation R about a
// WORLD-aligned axis through the helicopter's centre: M ← R·M (pre-multiplication). No
// glTranslatef: the position is written into column 4 of a copy of M handed to one glMultMatrixf;
// the stored M never holds it, so the update turns the helicopter in place instead of swinging it
// around the world origin.
#pragma once

#include "rotations/matrix_orientation.h"

namespace cglab::rotations {

class WorldMatrixOrientation final : public MatrixOrientation {
 public:
  const char* scheme() const override { return "world-matrix"; }
  const char* rule() const override { return "M <- R * M (pre-multiply: about world-aligned axes)"; }
  void apply(const RotationInput& input) override { matrix_ = input_matrix(input) * matrix_; }
  std::vector<GlCall> modeling_calls(const Vec3d& position) const override {
    return {GlCall::mult_matrix(placed(position))};
  }
  // M with the position in column 4 only — the matrix glMultMatrixf receives.
  Mat4d placed(const Vec3d& position) const {
    Mat4d m = matrix_;
    m.set_translation(position);
    return m;
  }
};

}  // namespace cglab::rotations
