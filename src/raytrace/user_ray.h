// One ray the user supplies (Assignment 4 Part I, item 1: "let the user provide the ray
// parameters o and d, then compute the discriminant and both roots"): for every object of a
// scene, the equation of the object along p(t) = o + t·d, its discriminant where the object is a
// quadric, its real roots, and the closest hit over all objects. What `cglab raytrace ray` prints
// (docs/raytrace-scenes.md, "A ray you supply") and the ray-casting lab's "cast a ray" panel draws.
//
//   sphere       (d·d) t² + 2 d·(o − c) t + (o − c)·(o − c) − R² = 0: A t² + B t + C = 0,
//                discriminant B² − 4AC; both roots when it is ≥ 0, none when negative.
//   cone         the NFF cone/cylinder's quadric |w(t)|² − r(s(t))² = 0 (w the part of o + t·d − base
//                across the axis, s the part along it, r linear in s); discriminant as above; the
//                roots kept are those on the finite surface, 0 ≤ s ≤ height.
//   plane        n·(o + t d) = offset: one root (none when d lies in the plane); discriminant null.
//   triangle     the root of its plane where the point lies inside the triangle; an NFF polygon
//   / polygon    (several triangles, one id) lists the roots of each of its triangles.
// Roots are in units of the given direction (not normalised) and increase. An object is hit where
// it has a root > 0; the ray's hit is the smallest such root over all objects.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/math/vec.h"
#include "raytrace/scene.h"

namespace cglab {
class JsonWriter;
}

namespace cglab::raytrace {

struct ObjectAlongRay {
  std::uint32_t id = 0;
  std::string kind;                        // "sphere", "plane", "triangle", "polygon", "cone", "cylinder"
  std::optional<double> discriminant;      // quadrics only
  std::vector<double> roots;               // increasing
  std::optional<double> hit_root() const;  // the smallest root > 0
};

struct UserRayHit {
  std::uint32_t id = 0;
  double t = 0;
  Vec3d point, normal;  // normal: the surface's unit normal there (outward for spheres and cones)
};

struct UserRay {
  Vec3d origin, direction;
  std::vector<ObjectAlongRay> objects;  // one per object id, in id order
  std::optional<UserRayHit> hit;
};

// `direction` must not be zero (the caller checks).
UserRay cast_user_ray(const Scene& scene, const Vec3d& origin, const Vec3d& direction);

void write_json(JsonWriter& json, const UserRay& ray);
// The same, readable: a line per object and the hit.
std::string describe(const UserRay& ray);

}  // namespace cglab::raytrace
