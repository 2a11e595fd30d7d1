// The packet path of Whitted tracing (tracer.h's trace_eye_packet): a pixel block's eye rays as
// one packet (Accelerator::closest_packet), each hit then shaded by the single-ray shading of
// tracer.cpp (tracer_shading.h's body, instantiated there alone: this unit compiles no copy of
// it, so that the render's single-ray code is compiled as it was without the packet path). The
// shadow rays stay one by one: as packets (Accelerator::occluded_packet) they measured slower on
// the SPD scenes, whose lights stand near the objects, so that a block's shadow rays diverge.
#include "raytrace/ray_packet.h"
#include "raytrace/tracer.h"

namespace cglab::raytrace {

extern template Vec3d Tracer::trace_ray<false>(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info,
                                               RayNode* node) const;
extern template Vec3d Tracer::shade<false>(const Ray& ray, const Hit& hit, int depth, RayStats& stats,
                                           PrimaryInfo* info, RayNode* node) const;

void Tracer::trace_eye_packet(const Ray* rays, int count, RayStats& stats, PrimaryInfo* infos, Vec3d* colors) const {
  stats.eye_rays += static_cast<std::uint64_t>(count);
  if (!accel_.packets_pay()) {
    for (int k = 0; k < count; ++k) colors[k] = trace(rays[k], 1, stats, infos ? &infos[k] : nullptr);
    return;
  }
  Hit hits[kPacketRays];
  accel_.closest_packet(rays, count, 0.0, INFINITY, hits);
  for (int k = 0; k < count; ++k) {
    if (!hits[k].found()) {  // as trace_ray: the background, the info left as it was
      colors[k] = scene_.background;
      continue;
    }
    ++stats.eye_hits;
    colors[k] = shade<false>(rays[k], hits[k], 1, stats, infos ? &infos[k] : nullptr, nullptr);
  }
}

}  // namespace cglab::raytrace
