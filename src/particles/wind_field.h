// The graduate feature (Assignment 5 Part I, "Graduate students only: add a substantial effect"):
// turbulent wind. With turbulence T > 0 the wind velocity the drag pulls toward is no longer the
// constant v_wind but a field
//   v_wind(p) = v_wind + T · ABC(p / L),
//   ABC(x, y, z) = (A sin z + C cos y,  B sin x + A cos z,  C sin y + B cos x),
// the Arnold–Beltrami–Childress flow (A, B, C = 1, √(2/3), √(1/3)): divergence-free, so it swirls
// particles without sources or sinks, with chaotic streamlines — smoke-like curling plumes. L is
// the length scale of the eddies. T = 0 (the default) is exactly the contract's constant wind.
#pragma once

#include <cmath>

#include "core/math/vec.h"

namespace cglab::particles {

inline constexpr double kAbcA = 1.0, kAbcB = 0.816496580927726, kAbcC = 0.5773502691896258;

// ABC(q) at q = p / L (no strength).
inline Vec3d abc_flow(double x, double y, double z) {
  return {kAbcA * std::sin(z) + kAbcC * std::cos(y), kAbcB * std::sin(x) + kAbcA * std::cos(z),
          kAbcC * std::sin(y) + kAbcB * std::cos(x)};
}

// v_wind(p) as defined above.
inline Vec3d wind_at(const Vec3d& wind, double turbulence, double scale, const Vec3d& p) {
  if (turbulence == 0) return wind;
  return wind + turbulence * abc_flow(p.x / scale, p.y / scale, p.z / scale);
}

}  // namespace cglab::particles
