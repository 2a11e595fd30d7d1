// Helicopter 4 of Assignment 2: orientation stored as a unit quaternion q, initially (1, 0, 0, 0).
// The six update quaternions (cos 7.5°, ±sin 7.5°·axis) are computed once. To turn like
// helicopter 2 (about the current local axes) the update is applied first, in local coordinates:
// q ← q·u, the quaternion twin of M ← M·R. Modeling transform: one glTranslatef (position) and one
// glRotatef from q's angle-axis form.
#pragma once

#include <array>

#include "core/math/quat.h"
#include "rotations/orientation.h"

namespace cglab::rotations {

class QuaternionOrientation final : public Orientation {
 public:
  QuaternionOrientation();
  const char* scheme() const override { return "quaternion"; }
  const char* rule() const override { return "q <- q * u (u precomputed per input; matches helicopter 2)"; }
  void apply(const RotationInput& input) override;
  void reset() override { q_ = Quatd::identity(); }
  Mat3d rotation() const override;
  std::vector<GlCall> modeling_calls(const Vec3d& position) const override;
  double drift() const override;
  void repair() override;

  const Quatd& quaternion() const { return q_; }
  void set_quaternion(const Quatd& q) { q_ = q; }
  // q as angle (degrees, in [0, 180]) and unit axis — the glRotatef arguments.
  AxisAngle<double> axis_angle_degrees() const;
  // The precomputed update quaternion of one input.
  const Quatd& update(const RotationInput& input) const { return updates_[input_index(input)]; }

 private:
  std::array<Quatd, 6> updates_;
  Quatd q_ = Quatd::identity();
};

}  // namespace cglab::rotations
