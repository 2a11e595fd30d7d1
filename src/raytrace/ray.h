// A ray p(t) = origin + t·direction, the direction not necessarily unit (the contract's eye ray
// direction is "world point − E"), and the closest-hit record.
#pragma once

#include <cstdint>

#include "core/math/vec.h"

namespace cglab::raytrace {

struct Ray {
  Vec3d origin;
  Vec3d direction;
  Vec3d at(double t) const { return origin + direction * t; }
};

constexpr std::uint32_t kNoPrimitive = UINT32_MAX;

struct Hit {
  double t = INFINITY;
  std::uint32_t primitive = kNoPrimitive;  // accelerator's primitive reference
  double u = 0, v = 0;                     // barycentrics for triangles
  bool found() const { return primitive != kNoPrimitive; }
};

}  // namespace cglab::raytrace
