// Eye-ray generation (see camera.h).
#include "raytrace/camera.h"

namespace cglab::raytrace {

RayCamera::RayCamera(const Camera& camera) : RayCamera(camera, camera.width, camera.height) {}

RayCamera::RayCamera(const Camera& camera, int columns, int rows) : c_(camera), columns_(columns), rows_(rows) {
  f_ = normalize(camera.center - camera.eye);
  s_ = normalize(cross(f_, camera.up));
  u_ = cross(s_, f_);
}

Ray RayCamera::ray(double i, double j) const {
  const double x = c_.left + i * (c_.right - c_.left) / (columns_ - 1);
  const double y = c_.bottom + j * (c_.top - c_.bottom) / (rows_ - 1);
  const Vec3d world = c_.eye + s_ * x + u_ * y + f_ * c_.near;
  return {c_.eye, world - c_.eye};
}

}  // namespace cglab::raytrace
