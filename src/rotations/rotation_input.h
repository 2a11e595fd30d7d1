// The six user inputs of Assignment 2 (+X, -X, +Y, -Y, +Z, -Z): each a 15° turn about one
// principal axis, positive counter-clockwise looking down the axis toward the origin (the
// glRotatef convention, docs/reference.md, "Rotations"). Every orientation scheme consumes these.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/math/mat.h"
#include "core/math/quat.h"

namespace cglab::rotations {

enum class Axis { X = 0, Y = 1, Z = 2 };

// The spec's fixed step: every input turns every helicopter by this much.
constexpr double kStepDegrees = 15.0;

struct RotationInput {
  Axis axis = Axis::X;
  int sign = +1;  // +1 or -1

  double degrees() const { return sign * kStepDegrees; }
  double radians() const { return cglab::radians(degrees()); }
  // "+X", "-Z": the action names of the lab and of `cglab rotations dump --input`.
  std::string name() const;
  friend bool operator==(const RotationInput&, const RotationInput&) = default;
};

// All six, in the order the panel and menu list them: +X -X +Y -Y +Z -Z.
const std::array<RotationInput, 6>& all_inputs();
// Index of an input in all_inputs() (for look-up tables such as the six update quaternions).
std::size_t input_index(const RotationInput& input);
// "+X" … "-Z" (case-insensitive axis letter); nullopt for anything else.
std::optional<RotationInput> parse_input(std::string_view name);

Vec3d axis_vector(Axis axis);
// The input as a 4×4 rotation matrix about its principal axis (what the matrix schemes multiply
// onto their stored orientation, on one side or the other).
Mat4d input_matrix(const RotationInput& input);
// The lecture's update quaternion (cos(θ/2), sin(θ/2)·axis) for one input.
Quatd input_quaternion(const RotationInput& input);

}  // namespace cglab::rotations
