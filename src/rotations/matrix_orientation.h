// What helicopters 2 and 3 of Assignment 2 share: the orientation stored as a 4×4 homogeneous
// matrix (initially identity, never holding the position) and updated by multiplying a 15°
// principal-axis rotation onto it. Which side it is multiplied on is the whole difference between
// them (local_matrix_orientation.h, world_matrix_orientation.h).
#pragma once

#include "rotations/orientation.h"

namespace cglab::rotations {

class MatrixOrientation : public Orientation {
 public:
  void reset() override { matrix_ = Mat4d::identity(); }
  Mat3d rotation() const override { return matrix_.linear(); }
  double drift() const override;
  void repair() override;

  // The stored orientation (no translation in it).
  const Mat4d& matrix() const { return matrix_; }
  void set_matrix(const Mat4d& m) { matrix_ = m; }

 protected:
  Mat4d matrix_ = Mat4d::identity();
};

}  // namespace cglab::rotations
