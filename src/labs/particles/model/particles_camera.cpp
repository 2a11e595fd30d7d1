// See particles_camera.h.
#include "labs/particles/model/particles_camera.h"

#include <algorithm>
#include <cmath>

#include "core/math/orbit.h"

namespace cglab {

Vec3d ParticlesCamera::eye() const {
  const double az = radians(azimuth_deg), el = radians(elevation_deg);
  return kSceneCentre + Vec3d{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance;
}

Mat4d ParticlesCamera::view_matrix() const { return look_at(eye(), kSceneCentre, Vec3d{0, 1, 0}); }

Mat4d ParticlesCamera::projection_matrix(int width, int height) const {
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double top = kNearPlane * std::tan(radians(kFieldOfViewDeg) / 2);
  return frustum(-top * aspect, top * aspect, -top, top, kNearPlane, kFarPlane);
}

bool ParticlesCamera::ray_through(double x, double y, int width, int height, Ray* ray) const {
  bool ok = false;
  const Mat4d inverse_pv = inverse(projection_matrix(width, height) * view_matrix(), &ok);
  if (!ok) return false;
  const double nx = 2 * x / width - 1, ny = 2 * y / height - 1;
  const Vec4d a = inverse_pv * Vec4d{nx, ny, -1, 1}, b = inverse_pv * Vec4d{nx, ny, 1, 1};
  ray->origin = a.xyz() / a.w;
  ray->direction = normalize(b.xyz() / b.w - ray->origin);
  return true;
}

double ParticlesCamera::radians_per_pixel(int height) { return radians(kFieldOfViewDeg) / std::max(1, height); }

}  // namespace cglab
