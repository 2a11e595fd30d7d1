// See helicopter_fleet.h.
#include "rotations/helicopter_fleet.h"

#include <algorithm>

#include "core/error.h"

namespace cglab::rotations {

HelicopterFleet::HelicopterFleet(Vec2d spacing)
    : schemes_{&euler_, &local_, &world_, &quaternion_},
      positions_{Vec3d{0, 0, 0}, Vec3d{spacing.x, 0, 0}, Vec3d{0, spacing.y, 0}, Vec3d{spacing.x, spacing.y, 0}} {
  if (!(spacing.x > 0) || !(spacing.y > 0)) throw Error("helicopter spacing must be positive");
}

void HelicopterFleet::apply(const RotationInput& input) {
  for (auto* scheme : schemes_) scheme->apply(input);
  history_.push_back(input);
}

void HelicopterFleet::reset() {
  for (auto* scheme : schemes_) scheme->reset();
  history_.clear();
}

void HelicopterFleet::repair() {
  for (auto* scheme : schemes_) scheme->repair();
}

double HelicopterFleet::worst_drift() const {
  double worst = 0;
  for (const auto* scheme : schemes_) worst = std::max(worst, scheme->drift());
  return worst;
}

}  // namespace cglab::rotations
