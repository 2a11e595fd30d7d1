// Helicopter 1 of Assignment 2: orientation stored as three X-Y-Z Euler angles (degrees, initially
// zero); each input adds ±15° to one of them. X-Y-Z Euler angles mean "turn about X, then about
// the new Y, then about the newest Z": R = Rx(α)·Ry(β)·Rz(γ). Since glRotatef multiplies onto the
// right of the current matrix (calls build the matrix left to right), the calls are issued in the
// order glRotatef(α, X), glRotatef(β, Y), glRotatef(γ, Z).
#pragma once

#include "rotations/orientation.h"

namespace cglab::rotations {

class EulerOrientation final : public Orientation {
 public:
  const char* scheme() const override { return "euler"; }
  const char* rule() const override;
  void apply(const RotationInput& input) override;
  void reset() override { angles_ = {}; }
  Mat3d rotation() const override;
  // glRotatef X, Y, Z (preceded by a glTranslatef only if the position is not the origin; the
  // spec's Euler helicopter sits at the origin, so normally there is none).
  std::vector<GlCall> modeling_calls(const Vec3d& position) const override;
  // Angles cannot drift: glRotatef rebuilds an exact rotation from them every frame.
  double drift() const override;
  void repair() override {}

  // The stored angles in degrees, (X, Y, Z), exactly the running sums of the inputs.
  const Vec3d& angles_degrees() const { return angles_; }
  void set_angles_degrees(const Vec3d& angles) { angles_ = angles; }
  // Gimbal lock: with the middle (Y) angle at ±90°, the X and Z turns happen about the same axis,
  // so the three angles describe only two degrees of freedom.
  bool gimbal_locked() const;

 private:
  Vec3d angles_{};
};

}  // namespace cglab::rotations
