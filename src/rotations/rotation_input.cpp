// See rotation_input.h.
#include "rotations/rotation_input.h"

namespace cglab::rotations {

std::string RotationInput::name() const {
  static constexpr const char* kLetters[] = {"X", "Y", "Z"};
  return std::string(sign > 0 ? "+" : "-") + kLetters[static_cast<int>(axis)];
}

const std::array<RotationInput, 6>& all_inputs() {
  static const std::array<RotationInput, 6> inputs = {
      {{Axis::X, +1}, {Axis::X, -1}, {Axis::Y, +1}, {Axis::Y, -1}, {Axis::Z, +1}, {Axis::Z, -1}}};
  return inputs;
}

std::size_t input_index(const RotationInput& input) {
  return static_cast<std::size_t>(static_cast<int>(input.axis) * 2 + (input.sign > 0 ? 0 : 1));
}

std::optional<RotationInput> parse_input(std::string_view name) {
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-')) return std::nullopt;
  RotationInput input;
  input.sign = name[0] == '+' ? +1 : -1;
  switch (name[1]) {
    case 'x':
    case 'X':
      input.axis = Axis::X;
      break;
    case 'y':
    case 'Y':
      input.axis = Axis::Y;
      break;
    case 'z':
    case 'Z':
      input.axis = Axis::Z;
      break;
    default:
      return std::nullopt;
  }
  return input;
}

Vec3d axis_vector(Axis axis) {
  switch (axis) {
    case Axis::X:
      return {1, 0, 0};
    case Axis::Y:
      return {0, 1, 0};
    case Axis::Z:
      return {0, 0, 1};
  }
  return {1, 0, 0};
}

Mat4d input_matrix(const RotationInput& input) {
  switch (input.axis) {
    case Axis::X:
      return rotation_x(input.radians());
    case Axis::Y:
      return rotation_y(input.radians());
    case Axis::Z:
      return rotation_z(input.radians());
  }
  return Mat4d::identity();
}

Quatd input_quaternion(const RotationInput& input) {
  return Quatd::from_axis_angle(axis_vector(input.axis), input.radians());
}

}  // namespace cglab::rotations
