// The common face of Assignment 2's four orientation schemes: each stores a helicopter's
// orientation its own way, turns it by the same six inputs, and says which legacy-GL calls build
// its modeling transform. The lab replays those calls; the tests compare them with independently
// composed rotations.
#pragma once

#include <vector>

#include "core/math/mat.h"
#include "rotations/gl_call.h"
#include "rotations/rotation_input.h"

namespace cglab::rotations {

class Orientation {
 public:
  virtual ~Orientation() = default;
  Orientation() = default;
  Orientation(const Orientation&) = default;
  Orientation& operator=(const Orientation&) = default;

  // The scheme's name in `cglab rotations dump` and in its debug group: "euler", "local-matrix",
  // "world-matrix", "quaternion" (docs/reference.md).
  virtual const char* scheme() const = 0;
  // One sentence for the panel: how the input is folded into the stored state.
  virtual const char* rule() const = 0;

  // Folds one input into the stored state (cumulatively).
  virtual void apply(const RotationInput& input) = 0;
  // Back to the identity orientation.
  virtual void reset() = 0;
  // The orientation the stored state currently represents, as a rotation matrix.
  virtual Mat3d rotation() const = 0;
  // The modeling calls, in issue order, that place a helicopter with this orientation at
  // `position` (issued after glPushMatrix, under the view transform).
  virtual std::vector<GlCall> modeling_calls(const Vec3d& position) const = 0;
  // How far the stored state has drifted from an exact rotation (0 = exact; core/math/rotation_repair.h).
  virtual double drift() const = 0;
  // Removes the drift (re-orthonormalise / renormalise); a no-op where none can accumulate.
  virtual void repair() = 0;
};

}  // namespace cglab::rotations
