// Eye rays exactly as docs/reference.md gives them: pixel (i, j), i from the left and j from the
// bottom, is the camera-space point (L + i(R−L)/(W−1), B + j(T−B)/(H−1), −N); with
// f = normalize(C − E), s = normalize(f × U), u = s × f the world point is E + x·s + y·u + N·f and
// the ray is E + t·(world point − E). Fractional (i, j) give the sub-pixel samples of --spp.
#pragma once

#include "raytrace/ray.h"
#include "raytrace/scene.h"

namespace cglab::raytrace {

class RayCamera {
 public:
  explicit RayCamera(const Camera& camera);
  // Samples a grid of `columns` × `rows` points spanning the frustum's [L, R] × [B, T]
  // (normally the camera's own W × H; SPD's corner grid is one larger).
  RayCamera(const Camera& camera, int columns, int rows);
  Ray ray(double i, double j) const;
  const Vec3d& forward() const { return f_; }

 private:
  Camera c_;
  int columns_, rows_;
  Vec3d s_, u_, f_;
};

}  // namespace cglab::raytrace
