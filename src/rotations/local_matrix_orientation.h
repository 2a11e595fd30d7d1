// Helicopter 2 of Assignment 2: stored 4×4 orientation M, every input rotation R about a principal
// axis of the helicopter's CURRENT LOCAL frame. A rotation about a local axis is applied in local
// coordinates, i.e. before M: M ← M·R (post-multiplication). Modeling transform: one glTranslatef
// (position) then one glMultMatrixf(M), so the helicopter turns about its own centre rather than
// about the world origin.
#pragma once

#include "rotations/matrix_orientation.h"

namespace cglab::rotations {

class LocalMatrixOrientation final : public MatrixOrientation {
 public:
  const char* scheme() const override { return "local-matrix"; }
  const char* rule() const override { return "M <- M * R (post-multiply: about the current local axes)"; }
  void apply(const RotationInput& input) override { matrix_ = matrix_ * input_matrix(input); }
  std::vector<GlCall> modeling_calls(const Vec3d& position) const override {
    return {GlCall::translate(position), GlCall::mult_matrix(matrix_)};
  }
};

}  // namespace cglab::rotations
