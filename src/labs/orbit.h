// The orbit camera's mouse rule, shared by the 3D labs: dragging turns the scene with the hand,
// the wheel zooms by a fixed factor per notch. One place for the feel, so every lab's camera
// answers the mouse alike.
#pragma once

#include <algorithm>
#include <cmath>

namespace cglab {

// Dragging by (dx, dy) pixels (y up): right turns the scene right (the camera swings left), up tips
// its near side up (the camera sinks). 0.4° per pixel; elevation kept off the poles.
inline void orbit_by_drag(double& azimuth_deg, double& elevation_deg, double dx, double dy) {
  azimuth_deg = std::remainder(azimuth_deg - dx * 0.4, 360.0);
  elevation_deg = std::clamp(elevation_deg - dy * 0.4, -89.0, 89.0);
}

// A distance (or scale) after `notches` wheel notches (positive: closer), ×0.9 each, in [lo, hi].
inline double zoom_by_scroll(double distance, double notches, double lo, double hi) {
  return std::clamp(distance * std::pow(0.9, notches), lo, hi);
}

}  // namespace cglab
