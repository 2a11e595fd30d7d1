// See euler_orientation.h.
#include "rotations/euler_orientation.h"

#include <cmath>

#include "core/math/rotation_repair.h"

namespace cglab::rotations {

const char* EulerOrientation::rule() const {
  return "angle[axis] += +-15 deg; modeling = Rx(x) * Ry(y) * Rz(z) from three glRotatef calls";
}

void EulerOrientation::apply(const RotationInput& input) {
  angles_[static_cast<std::size_t>(input.axis)] += input.degrees();
}

Mat3d EulerOrientation::rotation() const {
  return rotation3_x(cglab::radians(angles_.x)) * rotation3_y(cglab::radians(angles_.y)) *
         rotation3_z(cglab::radians(angles_.z));
}

std::vector<GlCall> EulerOrientation::modeling_calls(const Vec3d& position) const {
  std::vector<GlCall> calls;
  if (!(position == Vec3d{})) calls.push_back(GlCall::translate(position));
  calls.push_back(GlCall::rotate(angles_.x, axis_vector(Axis::X)));
  calls.push_back(GlCall::rotate(angles_.y, axis_vector(Axis::Y)));
  calls.push_back(GlCall::rotate(angles_.z, axis_vector(Axis::Z)));
  return calls;
}

double EulerOrientation::drift() const { return orthonormality_error(rotation()); }

bool EulerOrientation::gimbal_locked() const { return std::abs(std::cos(cglab::radians(angles_.y))) < 1e-9; }

}  // namespace cglab::rotations
