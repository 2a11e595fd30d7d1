// What a scene read by either ray-tracing reader (scene files, NFF) must satisfy, and a few eye
// rays traced through it — so the fuzzer drives the BVH build, the intersection routines and the
// shading with whatever geometry the readers let through (degenerate, coincident, huge, tiny).
#pragma once

#include <cmath>

#include "core/image.h"
#include "fuzz_support.h"
#include "raytrace/accelerator.h"
#include "raytrace/camera.h"
#include "raytrace/renderer.h"
#include "raytrace/tracer.h"

namespace cglab::fuzz {

inline bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline void check_scene(const raytrace::Scene& scene) {
  const raytrace::Camera& c = scene.camera;
  require(c.width >= 2 && c.height >= 2 && c.width <= kMaxImageSide && c.height <= kMaxImageSide,
          "raster size out of range");
  require(std::isfinite(c.left) && std::isfinite(c.right) && std::isfinite(c.bottom) && std::isfinite(c.top),
          "frustum not finite");
  require(c.near > 0 && std::isfinite(c.near), "near distance not positive");
  require(finite(c.eye) && finite(c.center) && finite(c.up), "camera not finite");
  require(finite(scene.background) && finite(scene.ambient), "background or ambient not finite");
  for (const auto& l : scene.lights) require(finite(l.position) && finite(l.intensity), "light not finite");
  for (const auto& m : scene.materials)
    require(finite(m.ka) && finite(m.kd) && finite(m.ks) && std::isfinite(m.shininess) && m.shininess >= 0 &&
                std::isfinite(m.reflect) && m.reflect >= 0 && std::isfinite(m.transmit) && m.transmit >= 0 &&
                std::isfinite(m.ior),
            "material '" + m.name + "' has a non-finite or negative coefficient");
  auto check_ids = [&](std::uint32_t object, std::uint32_t material) {
    require(object >= 1 && object <= scene.object_count, "object id out of range");
    require(material < scene.materials.size(), "material index out of range");
  };
  for (const auto& s : scene.spheres) {
    require(finite(s.center) && s.radius > 0 && std::isfinite(s.radius),
            "sphere with a radius <= 0 or non-finite values");
    check_ids(s.object, s.material);
  }
  for (const auto& p : scene.planes) {
    require(finite(p.normal) && std::abs(length(p.normal) - 1) < 1e-9, "plane normal not unit");
    require(std::isfinite(p.offset), "plane offset not finite (D overflowed when scaled with the normal)");
    check_ids(p.object, p.material);
  }
  for (const auto& t : scene.triangles) {
    require(finite(t.v[0]) && finite(t.v[1]) && finite(t.v[2]), "triangle vertex not finite");
    check_ids(t.object, t.material);
  }
  for (const auto& k : scene.cones) {
    require(finite(k.base) && finite(k.apex) && std::isfinite(k.base_radius) && std::isfinite(k.apex_radius),
            "cone not finite");
    check_ids(k.object, k.material);
  }
}

// Traces a 3 × 3 grid of eye rays spanning the frustum; no color may be NaN.
inline void trace_a_few_rays(const raytrace::Scene& scene) {
  const raytrace::Accelerator accel(scene);
  const raytrace::Tracer tracer(scene, accel);
  const raytrace::RayCamera camera(scene.camera, 3, 3);
  raytrace::RayStats stats;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const Vec3d color = tracer.trace_eye(camera.ray(i, j), stats);
      require(!std::isnan(color.x) && !std::isnan(color.y) && !std::isnan(color.z), "NaN color");
      raytrace::to_byte(color.x), raytrace::to_byte(color.y), raytrace::to_byte(color.z);
    }
}

}  // namespace cglab::fuzz
