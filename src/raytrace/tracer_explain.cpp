// The pixel inspector's instantiation of Whitted tracing: the same body (tracer_shading.h), recording
// the ray tree (ray_explanation.h).
#include "raytrace/tracer.h"

#include "raytrace/ray_explanation.h"
#include "raytrace/tracer_shading.h"

namespace cglab::raytrace {

Vec3d Tracer::explain_eye(const Ray& ray, RayNode& root, RayStats& stats) const {
  ++stats.eye_rays;
  root.kind = RayKind::eye;
  root.depth = 1;
  root.ray = ray;
  return trace_ray<true>(ray, 1, stats, nullptr, &root);
}

}  // namespace cglab::raytrace
