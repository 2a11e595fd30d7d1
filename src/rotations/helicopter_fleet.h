// Assignment 2's four helicopters together: one orientation scheme each, at positions forming a
// rectangle (1 at the world origin, 2 on the X axis, 3 on the Y axis, 4 completing the rectangle),
// all turned by every input. Also the inputs applied since the last reset, for the panel and
// `cglab rotations dump`.
#pragma once

#include <array>
#include <vector>

#include "rotations/euler_orientation.h"
#include "rotations/local_matrix_orientation.h"
#include "rotations/quaternion_orientation.h"
#include "rotations/world_matrix_orientation.h"

namespace cglab::rotations {

class HelicopterFleet {
 public:
  static constexpr std::size_t kCount = 4;

  // `spacing` = (distance of helicopter 2 along X, distance of helicopter 3 along Y), both > 0.
  explicit HelicopterFleet(Vec2d spacing = {7.0, 5.0});
  HelicopterFleet(const HelicopterFleet&) = delete;
  HelicopterFleet& operator=(const HelicopterFleet&) = delete;

  // Turns all four by the same input, each in its own way.
  void apply(const RotationInput& input);
  // Identity orientations, empty history.
  void reset();
  // Re-orthonormalises / renormalises every stored rotation (core/math/rotation_repair.h).
  void repair();

  // Helicopters in spec order (0 = Euler, 1 = local matrix, 2 = world matrix, 3 = quaternion).
  const Orientation& orientation(std::size_t i) const { return *schemes_[i]; }
  const Vec3d& position(std::size_t i) const { return positions_[i]; }
  std::vector<GlCall> modeling_calls(std::size_t i) const { return schemes_[i]->modeling_calls(positions_[i]); }
  // Largest drift of any helicopter.
  double worst_drift() const;

  EulerOrientation& euler() { return euler_; }
  const EulerOrientation& euler() const { return euler_; }
  const LocalMatrixOrientation& local_matrix() const { return local_; }
  const WorldMatrixOrientation& world_matrix() const { return world_; }
  const QuaternionOrientation& quaternion() const { return quaternion_; }

  const std::vector<RotationInput>& history() const { return history_; }

 private:
  EulerOrientation euler_;
  LocalMatrixOrientation local_;
  WorldMatrixOrientation world_;
  QuaternionOrientation quaternion_;
  std::array<Orientation*, kCount> schemes_;
  std::array<Vec3d, kCount> positions_;
  std::vector<RotationInput> history_;
};

}  // namespace cglab::rotations
