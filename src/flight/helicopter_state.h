// One flying helicopter of Assignment 3 Part I: its base pose and its subparts' joint angles.
// Frame (docs/reference.md): local y up, nose along local −z; pitch turns about local x, yaw about
// local y, roll about local z, each post-multiplied (pose ← pose·R) so it turns about the
// helicopter's *current* axes; forward moves along the current −z.
#pragma once

#include <vector>

#include "core/math/mat.h"
#include "helicopter/helicopter_model.h"

namespace cglab::flight {

struct HelicopterState {
  Mat4d pose = Mat4d::identity();  // helicopter frame -> world
  std::vector<double> angles_deg;  // one per model part (helicopter::Model::rest_angles())
  bool rotors_spinning = true;
  double rotor_speed_dps = 360;  // main rotor, degrees per second; the tail rotor turns 3× faster

  HelicopterState() = default;
  HelicopterState(const helicopter::Model& model, const Mat4d& start_pose);

  void pitch(double degrees);
  void yaw(double degrees);
  void roll(double degrees);
  void forward(double distance);
  // Turns the part's joint by `degrees`, clamped to its limits (rotors wrap).
  void move_part(const helicopter::Model& model, std::size_t part, double degrees);
  // Animation: spins the rotors by dt seconds' worth when rotors_spinning.
  void update(const helicopter::Model& model, double dt);
};

// Gram–Schmidt on the linear part (x, then y, z = x × y): keeps thousands of incremental turns
// rigid, so the pose's inverse stays its transpose.
Mat4d orthonormalized(const Mat4d& pose);

}  // namespace cglab::flight
