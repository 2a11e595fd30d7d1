// The packet path of Whitted tracing (tracer.h's trace_eye_packet): a pixel block's eye rays as
// one packet, their hits' shadow rays per light as packets (accelerator.h), then the shading
// body of tracer_shading.h. A translation unit of its own, so that the render's single-ray
// instantiation in tracer.cpp is compiled as it was without it (GCC's inlining there depends on
// what else the unit holds); the secondary rays go through tracer.cpp's trace_ray.
#include <cmath>

#include "raytrace/ray_packet.h"
#include "raytrace/tracer.h"
#include "raytrace/tracer_shading.h"

namespace cglab::raytrace {

extern template Vec3d Tracer::trace_ray<false>(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info,
                                               RayNode* node) const;

void Tracer::trace_eye_packet(const Ray* rays, int count, RayStats& stats, PrimaryInfo* infos, Vec3d* colors) const {
  stats.eye_rays += static_cast<std::uint64_t>(count);
  if (!accel_.packets_pay()) {
    for (int k = 0; k < count; ++k) colors[k] = trace(rays[k], 1, stats, infos ? &infos[k] : nullptr);
    return;
  }
  Hit hits[kPacketRays];
  accel_.closest_packet(rays, count, 0.0, INFINITY, hits);
  const std::size_t lights = scene_.lights.size();
  if (lights == 0 || lights > kPacketLights) {  // no shadow rays (or too many lights): shaded one by one
    for (int k = 0; k < count; ++k) {
      if (!hits[k].found()) {
        colors[k] = scene_.background;
        continue;
      }
      ++stats.eye_hits;
      colors[k] = shade<false>(rays[k], hits[k], 1, stats, infos ? &infos[k] : nullptr, nullptr);
    }
    return;
  }
  // The hits' points, then each light's shadow rays from the points that face it as one packet
  // (the rays shade_at would cast, in the same arithmetic), then the shading with their answers.
  FacingPoint points[kPacketRays];
  Vec3d shadow_origins[kPacketRays];
  bool visible[kPacketRays][kPacketLights];
  for (int k = 0; k < count; ++k) {
    if (!hits[k].found()) continue;
    points[k] = facing_point(rays[k], hits[k]);
    shadow_origins[k] = offset_point(points[k].surface.position, points[k].geometric_normal);
  }
  for (std::size_t i = 0; i < lights; ++i) {
    const Light& light = scene_.lights[i];
    Ray shadows[kPacketRays];
    int lane_of[kPacketRays], cast = 0;
    for (int k = 0; k < count; ++k) {
      visible[k][i] = false;
      if (!hits[k].found() || !(dot(points[k].normal, light.position - points[k].surface.position) > 0)) continue;
      lane_of[cast] = k;
      shadows[cast++] = shadow_ray(shadow_origins[k], light);
    }
    bool blocked[kPacketRays];
    accel_.occluded_packet(shadows, cast, 0.0, 1.0, blocked);
    for (int c = 0; c < cast; ++c) visible[lane_of[c]][i] = !blocked[c];
  }
  for (int k = 0; k < count; ++k) {
    if (!hits[k].found()) {
      colors[k] = scene_.background;
      continue;
    }
    ++stats.eye_hits;
    colors[k] =
        shade<false, true>(rays[k], hits[k], 1, stats, infos ? &infos[k] : nullptr, nullptr, &points[k], visible[k]);
  }
}

}  // namespace cglab::raytrace
