// Whitted shading (see tracer.h): the render's instantiation, without recording.
#include "raytrace/tracer.h"

#include <algorithm>
#include <cmath>

#include "raytrace/tracer_shading.h"

namespace cglab::raytrace {

Vec3d offset_point(const Vec3d& p, const Vec3d& n) {
  const double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1e-300});
  return p + n * (scale * 0x1p-32);
}

Vec3d Tracer::trace_eye(const Ray& ray, RayStats& stats, PrimaryInfo* info) const {
  ++stats.eye_rays;
  return trace(ray, 1, stats, info);
}

Vec3d Tracer::trace(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info) const {
  return trace_ray<false>(ray, depth, stats, info, nullptr);
}

// Out of line here, for the packet path's translation unit (tracer_packet.cpp), which shades its
// hits through them without compiling copies of its own.
template Vec3d Tracer::trace_ray<false>(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info,
                                        RayNode* node) const;
template Vec3d Tracer::shade<false>(const Ray& ray, const Hit& hit, int depth, RayStats& stats, PrimaryInfo* info,
                                    RayNode* node) const;

}  // namespace cglab::raytrace
