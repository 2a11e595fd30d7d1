// The particles' color scales (Assignment 5 Part II, "Do something interesting with color"): speed
// on a blue → cyan → green → yellow → red ramp, and age from a hot white-yellow birth through
// orange to a dim red death that also fades out (alpha), so old particles vanish gently. Both map
// [0, 1] (clamped); the lab's legend draws the same functions.
#pragma once

#include <algorithm>
#include <cmath>

namespace cglab {

struct Rgba {
  unsigned char r = 0, g = 0, b = 0, a = 255;
};

namespace color_scale_detail {
struct Stop {
  double at, r, g, b, a;
};
template <std::size_t N> Rgba ramp(const Stop (&stops)[N], double f) {
  f = std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 1.0;
  std::size_t k = 1;
  while (k + 1 < N && f > stops[k].at) ++k;
  const Stop& a = stops[k - 1];
  const Stop& b = stops[k];
  const double t = (f - a.at) / (b.at - a.at);
  auto mix = [t](double x, double y) { return static_cast<unsigned char>(std::lround(255 * (x + (y - x) * t))); };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}
}  // namespace color_scale_detail

inline Rgba speed_color(double f) {
  static const color_scale_detail::Stop stops[] = {{0.0, 0.15, 0.25, 0.95, 0.85},
                                                   {0.25, 0.1, 0.8, 1.0, 0.9},
                                                   {0.5, 0.25, 0.95, 0.35, 0.95},
                                                   {0.75, 1.0, 0.85, 0.15, 1.0},
                                                   {1.0, 1.0, 0.2, 0.1, 1.0}};
  return color_scale_detail::ramp(stops, f);
}

// f = fraction of the maximum life already used (0 newborn, 1 about to die).
inline Rgba age_color(double f) {
  static const color_scale_detail::Stop stops[] = {{0.0, 1.0, 1.0, 0.85, 1.0},
                                                   {0.3, 1.0, 0.8, 0.25, 0.95},
                                                   {0.65, 0.95, 0.35, 0.1, 0.75},
                                                   {1.0, 0.45, 0.05, 0.05, 0.25}};
  return color_scale_detail::ramp(stops, f);
}

}  // namespace cglab
