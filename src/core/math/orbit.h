// The one orbit camera of the 3D labs: dragging turns the scene with the hand,
// the wheel zooms by a fixed factor per notch, and the eye orbits the look-at point about the up
// axis. One place for the feel and the geometry, so every lab's camera answers the mouse alike.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/math/mat.h"
#include "core/math/vec.h"

namespace cglab {

// Degrees of orbit per pixel dragged, in every lab.
inline constexpr double kOrbitDegreesPerPixel = 0.4;

// Dragging by (dx, dy) pixels (y up): right turns the scene right (the camera swings left), up tips
// its near side up (the camera sinks). Elevation kept within ±max_elevation_deg, off the poles.
inline void orbit_by_drag(double& azimuth_deg, double& elevation_deg, double dx, double dy,
                          double max_elevation_deg = 89.0) {
  azimuth_deg = std::remainder(azimuth_deg - dx * kOrbitDegreesPerPixel, 360.0);
  elevation_deg = std::clamp(elevation_deg - dy * kOrbitDegreesPerPixel, -max_elevation_deg, max_elevation_deg);
}

// A distance (or scale) after `notches` wheel notches (positive: closer), ×0.9 each, in [lo, hi].
inline double zoom_by_scroll(double distance, double notches, double lo, double hi) {
  return std::clamp(distance * std::pow(0.9, notches), lo, hi);
}

// The eye orbited about `center`: `offset` (eye − center at azimuth 0, elevation 0) turned by
// azimuth about `up`, then tilted toward `up` by elevation on top of the elevation it already has
// (the result kept within ±max_elevation_deg so that gluLookAt's up never becomes parallel to the
// view), at `distance_scale` times its length. With up = +y and offset = (0, 0, d) this is
// center + d·(cos e·sin a, sin e, cos e·cos a).
inline Vec3d orbit_eye(const Vec3d& center, const Vec3d& up_direction, const Vec3d& offset, double azimuth_deg,
                       double elevation_deg, double distance_scale = 1.0, double max_elevation_deg = 89.0) {
  const Vec3d up = normalize(up_direction);
  const Vec3d turned = rotation3_axis_angle(up, radians(azimuth_deg)) * offset;
  const double len = length(turned);
  if (!(len > 0)) return center;
  const double start = std::asin(std::clamp(dot(turned / len, up), -1.0, 1.0));
  const double limit = radians(max_elevation_deg);
  const double elevation = std::clamp(start + radians(elevation_deg), -limit, limit);
  Vec3d flat = turned - up * dot(turned, up);
  if (!(length_squared(flat) > 0)) flat = cross(up, std::abs(up.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0));
  flat = normalize(flat);
  return center + (flat * std::cos(elevation) + up * std::sin(elevation)) * (len * distance_scale);
}

}  // namespace cglab
