// The body of Whitted tracing (tracer.h): Tracer::trace_ray and Tracer::shade, templates on
// whether they record the ray tree (ray_explanation.h). Included by exactly two files, each
// instantiating one flag: tracer.cpp the render's (false: the recording compiled out) and
// tracer_explain.cpp the pixel inspector's (true). One body, so the explanation and the render
// compute the same thing; two translation units, so the inspector's instantiation cannot change
// how the compiler optimizes the render's (a helper called from both in one unit would, for
// instance, no longer be inlined as called once). Not a public header.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "raytrace/ray_explanation.h"
#include "raytrace/tracer.h"

namespace cglab::raytrace {

// A child node of the tree being recorded, its ray set before it is traced.
inline std::shared_ptr<RayNode> explained_child(RayKind kind, int depth, const Ray& ray) {
  auto node = std::make_shared<RayNode>();
  node->kind = kind;
  node->depth = depth;
  node->ray = ray;
  return node;
}

template <bool kExplain>
Vec3d Tracer::trace_ray(const Ray& ray, int depth, RayStats& stats, PrimaryInfo* info, RayNode* node) const {
  const Hit hit = accel_.closest(ray, 0.0, INFINITY);
  if (!hit.found()) {
    if constexpr (kExplain) node->color = scene_.background;
    return scene_.background;
  }
  if (depth == 1) ++stats.eye_hits;
  if constexpr (kExplain) {
    const Vec3d color = shade<true>(ray, hit, depth, stats, info, node);
    node->color = color;
    return color;
  } else {
    return shade<false>(ray, hit, depth, stats, info, nullptr);
  }
}

template <bool kExplain> Vec3d Tracer::shade(const Ray& ray, const Hit& hit, int depth, RayStats& stats,
                                             PrimaryInfo* info, RayNode* node) const {
  if constexpr (!kExplain) {
    // No light to shade and no record of the point asked for: if the material spawns no ray
    // either, the color is the ambient term alone (below, the same product), and only the hit's
    // object and material are read (Accelerator::owner), not its point and normals.
    if (scene_.lights.empty() && !(info && info->geometry)) {
      const Accelerator::Owner owner = accel_.owner(hit);
      const Material& m = scene_.materials[owner.material];
      if (depth >= max_depth_ || (!(m.reflect > 0) && !(m.transmit > 0))) {
        if (info) info->object = owner.object;
        return m.ka * scene_.ambient;
      }
    }
  }
  const SurfacePoint sp = accel_.surface(ray, hit);
  const Material& m = scene_.materials[sp.material];
  // Face the normals toward the ray; the geometric one decides which side the ray came from
  // (for a sphere: whether the ray started inside, i.e. is leaving the medium).
  const bool leaving = dot(sp.geometric_normal, ray.direction) > 0;
  const Vec3d ng = leaving ? -sp.geometric_normal : sp.geometric_normal;
  Vec3d n = leaving ? -sp.shading_normal : sp.shading_normal;
  if (dot(n, ng) < 0) n = ng;  // an interpolated normal may lean past the surface at silhouettes
  const Vec3d p = sp.position;
  // A hit with no light to shade and no ray to spawn is its ambient term alone: the view direction
  // (a square root and a division) is worked out only where something uses it.
  const bool spawns = depth < max_depth_ && (m.reflect > 0 || m.transmit > 0);
  const bool lit_or_spawns = !scene_.lights.empty() || spawns;
  const double dlen = info || lit_or_spawns ? length(ray.direction) : 1.0;
  if (info) {
    info->object = sp.object;
    info->normal = n;
    info->distance = hit.t * dlen;
  }

  Vec3d color = m.ka * scene_.ambient;
  if constexpr (kExplain) {
    node->hit = true;
    node->object = sp.object;
    node->t = hit.t;
    node->point = p;
    node->normal = n;
    node->ambient = color;
  }
  if (!lit_or_spawns) return color;
  const Vec3d v = ray.direction * (-1.0 / dlen);
  const Vec3d shadow_origin = offset_point(p, ng);
  for (const Light& light : scene_.lights) {
    LightTerm* term = nullptr;
    if constexpr (kExplain) {
      term = &node->lights.emplace_back();
      term->index = int(&light - scene_.lights.data());
    }
    const Vec3d to_light = light.position - p;
    const double n_dot = dot(n, to_light);
    if (!(n_dot > 0)) continue;  // surface faces away: no shadow ray, no contribution
    ++stats.shadow_rays;
    // The light sits at t = 1 on this ray; objects strictly between count.
    const Ray shadow{shadow_origin, light.position - shadow_origin};
    if constexpr (kExplain) term->facing = true, term->shadow_ray = shadow;
    if (accel_.occluded(shadow, 0.0, 1.0)) continue;
    const Vec3d l = normalize(to_light);
    const double nl = dot(n, l);
    const Vec3d r = n * (2 * nl) - l;
    const double rv = std::max(0.0, dot(r, v));
    color += light.intensity * (m.kd * nl + m.ks * std::pow(rv, m.shininess));
    if constexpr (kExplain) {
      term->visible = true;
      term->diffuse = light.intensity * (m.kd * nl);
      term->specular = light.intensity * (m.ks * std::pow(rv, m.shininess));
    }
  }

  if (!spawns) return color;
  const bool reflects = m.reflect > 0, transmits = m.transmit > 0;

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
    const Ray mirror{offset_point(p, ng), mirror_dir};
    if constexpr (kExplain) {
      const auto child = explained_child(RayKind::reflect, depth + 1, mirror);
      color += trace_ray<true>(mirror, depth + 1, stats, nullptr, child.get()) * mirror_weight;
      if (reflects || !total_internal) node->reflect = SecondaryRay{Vec3d(m.reflect), child, false};
      if (total_internal) node->transmit = SecondaryRay{Vec3d(m.transmit), child, true};
    } else {
      color += trace_ray<false>(mirror, depth + 1, stats, nullptr, nullptr) * mirror_weight;
    }
  }
  if (transmits && !total_internal) {
    ++stats.refract_rays;
    const Ray refracted{offset_point(p, -ng), refracted_dir};
    if constexpr (kExplain) {
      const auto child = explained_child(RayKind::refract, depth + 1, refracted);
      color += trace_ray<true>(refracted, depth + 1, stats, nullptr, child.get()) * m.transmit;
      node->transmit = SecondaryRay{Vec3d(m.transmit), child, false};
    } else {
      color += trace_ray<false>(refracted, depth + 1, stats, nullptr, nullptr) * m.transmit;
    }
  }
  return color;
}

}  // namespace cglab::raytrace
