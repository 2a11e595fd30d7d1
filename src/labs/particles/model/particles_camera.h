// The particles lab's camera (Assignment 5; the one orbit rule of core/math/orbit.h):
// an orbit about the scene centre at the camera.* controls' azimuth, elevation and distance, a
// 45° perspective, and the ray through a point of the view for picking. GL-free: the view loads
// these matrices into GL and hands the model rays, so a test can pick without a window.
#pragma once

#include "core/math/mat.h"
#include "core/math/vec.h"

namespace cglab {

struct Ray {
  Vec3d origin, direction;  // direction of unit length
};

struct ParticlesCamera {
  double azimuth_deg = 20, elevation_deg = 18, distance = 11;

  static constexpr double kFieldOfViewDeg = 45, kNearPlane = 0.1, kFarPlane = 200;
  static inline const Vec3d kSceneCentre{0.0, 0.8, 0.0};

  Vec3d eye() const;
  Mat4d view_matrix() const;
  Mat4d projection_matrix(int width, int height) const;
  // The ray from the near plane through window point (x, y) (pixels, y up from the bottom) of a
  // width × height view; false if the matrices cannot be inverted.
  bool ray_through(double x, double y, int width, int height, Ray* ray) const;
  // The angle one pixel spans at the centre of a view `height` pixels tall (for pick tolerances).
  static double radians_per_pixel(int height);
};

}  // namespace cglab
