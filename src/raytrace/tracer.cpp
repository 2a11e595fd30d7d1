// Whitted shading (see tracer.h).
#include "raytrace/tracer.h"

#include <algorithm>
#include <cmath>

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
  const Hit hit = accel_.closest(ray, 0.0, INFINITY);
  if (!hit.found()) return scene_.background;
  if (depth == 1) ++stats.eye_hits;
  return shade(ray, hit, depth, stats, info);
}

Vec3d Tracer::shade(const Ray& ray, const Hit& hit, int depth, RayStats& stats, PrimaryInfo* info) const {
  const SurfacePoint sp = accel_.surface(ray, hit);
  const Material& m = scene_.materials[sp.material];
  // Face the normals toward the ray; the geometric one decides which side the ray came from
  // (for a sphere: whether the ray started inside, i.e. is leaving the medium).
  const bool leaving = dot(sp.geometric_normal, ray.direction) > 0;
  const Vec3d ng = leaving ? -sp.geometric_normal : sp.geometric_normal;
  Vec3d n = leaving ? -sp.shading_normal : sp.shading_normal;
  if (dot(n, ng) < 0) n = ng;  // an interpolated normal may lean past the surface at silhouettes
  const Vec3d p = sp.position;
  const double dlen = length(ray.direction);
  const Vec3d v = ray.direction * (-1.0 / dlen);
  if (info) {
    info->object = sp.object;
    info->normal = n;
    info->distance = hit.t * dlen;
  }

  Vec3d color = m.ka * scene_.ambient;
  const Vec3d shadow_origin = offset_point(p, ng);
  for (const Light& light : scene_.lights) {
    const Vec3d to_light = light.position - p;
    const double n_dot = dot(n, to_light);
    if (!(n_dot > 0)) continue;  // surface faces away: no shadow ray, no contribution
    ++stats.shadow_rays;
    // The light sits at t = 1 on this ray; objects strictly between count.
    const Ray shadow{shadow_origin, light.position - shadow_origin};
    if (accel_.occluded(shadow, 0.0, 1.0)) continue;
    const Vec3d l = normalize(to_light);
    const double nl = dot(n, l);
    const Vec3d r = n * (2 * nl) - l;
    const double rv = std::max(0.0, dot(r, v));
    color += light.intensity * (m.kd * nl + m.ks * std::pow(rv, m.shininess));
  }

  if (depth >= max_depth_) return color;
  const bool reflects = m.reflect > 0, transmits = m.transmit > 0;
  if (!reflects && !transmits) return color;

  const Vec3d dn = -v;
  const double cos_i = -dot(dn, n);  // > 0: n faces the ray
  const Vec3d mirror_dir = dn + n * (2 * cos_i);
  Vec3d refracted_dir{};
  bool total_internal = false;
  if (transmits) {
    const double eta = leaving ? m.ior : 1.0 / m.ior;  // n1 / n2
    const double k = 1 - eta * eta * (1 - cos_i * cos_i);
    if (k < 0) {
      total_internal = true;
    } else {
      refracted_dir = dn * eta + n * (eta * cos_i - std::sqrt(k));
    }
  }
  const double mirror_weight = m.reflect + (total_internal ? m.transmit : 0);
  if (mirror_weight > 0 || (spd_rules_ && transmits)) {
    ++stats.reflect_rays;
    color += trace({offset_point(p, ng), mirror_dir}, depth + 1, stats) * mirror_weight;
  }
  if (transmits && !total_internal) {
    ++stats.refract_rays;
    color += trace({offset_point(p, -ng), refracted_dir}, depth + 1, stats) * m.transmit;
  }
  return color;
}

}  // namespace cglab::raytrace
