// Whitted ray tracing with the contract's illumination equation (docs/reference.md, "Ray casting"):
//   color = ka·Ia + Σ visible lights Il·(kd·max(0, N·L) + ks·max(0, R·V)^shininess [N·L > 0])
//           + reflect·(mirror ray) + transmit·(refracted ray; total internal reflection → mirror)
// N faces the ray; a shadow ray is cast only where N·L > 0 (SPD-Readme.txt rule 10; the term is 0
// otherwise anyway); the eye ray has depth 1 and a depth-5 ray spawns nothing. Counts every ray.
// One implementation serves the render and the pixel inspector: a template flag
// records the ray tree (ray_explanation.h) and is false — the recording compiled out — on the
// render's path.
#pragma once

#include <cstdint>

#include "raytrace/accelerator.h"
#include "raytrace/scene.h"

namespace cglab::raytrace {

struct RayNode;

struct RayStats {
  std::uint64_t eye_rays = 0, eye_hits = 0, reflect_rays = 0, refract_rays = 0, shadow_rays = 0;
  std::uint64_t total() const { return eye_rays + reflect_rays + refract_rays + shadow_rays; }
  RayStats& operator+=(const RayStats& o) {
    eye_rays += o.eye_rays, eye_hits += o.eye_hits, reflect_rays += o.reflect_rays;
    refract_rays += o.refract_rays, shadow_rays += o.shadow_rays;
    return *this;
  }
};

// What the eye ray of a sample saw, besides its color (for --ids and the lab's views).
struct PrimaryInfo {
  bool geometry = true;      // asked for: the normal and distance too (false: the object alone)
  std::uint32_t object = 0;  // 0: background
  Vec3d normal{};            // unit shading normal facing the eye (zero on background)
  double distance = INFINITY;
};

// Moves a surface point off its surface along the (unit) normal n far enough that a ray leaving
// it cannot hit the same surface again through rounding: a relative offset of the coordinates'
// magnitude, so it works at any scene scale (2^-32 relative is ~10^7 double ulps).
Vec3d offset_point(const Vec3d& p, const Vec3d& n);

class Tracer {
 public:
  // spd_rules: SPD-Readme.txt rule 8 — every transmitter also spawns a mirror ray, even with a
  // zero reflect weight (the SPD gears' glass has Ks = 0; its reflection rays are in the table).
  Tracer(const Scene& scene, const Accelerator& accel, int max_depth = 5, bool spd_rules = false)
      : scene_(scene), accel_(accel), max_depth_(max_depth), spd_rules_(spd_rules) {}

  // The color of an eye ray (depth 1), counted as such; `info` may be null.
  Vec3d trace_eye(const Ray& ray, RayStats& stats, PrimaryInfo* info = nullptr) const;
  // The color along a ray of the given depth (secondary rays: misses give the background).
  Vec3d trace(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info = nullptr) const;
  // trace_eye of `count` rays (at most kPacketRays: a pixel block of a tile), the eye rays traced
  // as one packet (Accelerator::closest_packet), each hit shaded as trace_eye shades it (shadow,
  // mirror and refracted rays one by one): colors[k] and infos[k] (infos may be null) as
  // trace_eye(rays[k], stats, &infos[k]) gives them. Ray by ray where packets do not pay.
  void trace_eye_packet(const Ray* rays, int count, RayStats& stats, PrimaryInfo* infos, Vec3d* colors) const;
  // Whether trace_eye_packet traces packets here (Accelerator::packets_pay), or ray by ray.
  bool packets_pay() const { return accel_.packets_pay(); }
  // trace_eye, recording the ray tree into `root` (its kind, depth and ray are set here): the
  // same arithmetic, so the color returned is the one trace_eye returns.
  Vec3d explain_eye(const Ray& ray, RayNode& root, RayStats& stats) const;

 private:
  // kExplain: record into *node (whose kind, depth and ray the caller has set).
  template <bool kExplain>
  Vec3d trace_ray(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info, RayNode* node) const;
  template <bool kExplain>
  Vec3d shade(const Ray& ray, const Hit& hit, int depth, RayStats& stats, PrimaryInfo* info, RayNode* node) const;

  const Scene& scene_;
  const Accelerator& accel_;
  int max_depth_;
  bool spd_rules_;
};

}  // namespace cglab::raytrace
