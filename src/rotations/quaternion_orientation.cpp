// See quaternion_orientation.h.
#include "rotations/quaternion_orientation.h"

#include "core/math/rotation_repair.h"

namespace cglab::rotations {

QuaternionOrientation::QuaternionOrientation() {
  for (const auto& input : all_inputs()) updates_[input_index(input)] = input_quaternion(input);
}

void QuaternionOrientation::apply(const RotationInput& input) { q_ = q_ * update(input); }

// glRotatef normalises its axis, so what GL draws is the rotation of q/‖q‖ however far ‖q‖ drifts.
Mat3d QuaternionOrientation::rotation() const { return to_matrix3(normalize(q_)); }

AxisAngle<double> QuaternionOrientation::axis_angle_degrees() const {
  AxisAngle<double> a = to_axis_angle(q_);
  a.angle = cglab::degrees(a.angle);
  return a;
}

std::vector<GlCall> QuaternionOrientation::modeling_calls(const Vec3d& position) const {
  const AxisAngle<double> a = axis_angle_degrees();
  return {GlCall::translate(position), GlCall::rotate(a.angle, a.axis)};
}

double QuaternionOrientation::drift() const { return unit_error(q_); }

void QuaternionOrientation::repair() { q_ = renormalized(q_); }

}  // namespace cglab::rotations
