// See user_ray.h.
#include "raytrace/user_ray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/json.h"

namespace cglab::raytrace {

namespace {

// The real roots of A t² + B t + C = 0 in increasing order, by the form that loses no digits to
// cancellation (q = −(B + sign(B)·√D)/2, roots q/A and C/q). A = 0: the one root of B t + C = 0.
std::vector<double> quadratic_roots(double a, double b, double c, double discriminant) {
  if (a == 0) return b != 0 ? std::vector<double>{-c / b} : std::vector<double>{};
  if (discriminant < 0) return {};
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double t0 = q / a, t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

ObjectAlongRay sphere_along(const Sphere& s, const Vec3d& o, const Vec3d& d) {
  const Vec3d oc = o - s.center;
  const double a = dot(d, d), b = 2 * dot(d, oc), c = dot(oc, oc) - s.radius * s.radius;
  const double discriminant = b * b - 4 * a * c;
  return {s.object, "sphere", discriminant, quadratic_roots(a, b, c, discriminant)};
}

struct ConeFrame {
  Vec3d axis;            // unit, base to apex
  double height, slope;  // r(s) = base_radius + slope·s
};
ConeFrame frame_of(const Cone& k) {
  const Vec3d along = k.apex - k.base;
  const double height = length(along);
  return {along / height, height, (k.apex_radius - k.base_radius) / height};
}

ObjectAlongRay cone_along(const Cone& k, const Vec3d& o, const Vec3d& d) {
  const ConeFrame f = frame_of(k);
  const Vec3d q = o - k.base;
  const double qa = dot(q, f.axis), da = dot(d, f.axis);
  const Vec3d w0 = q - f.axis * qa, wd = d - f.axis * da;
  const double r0 = k.base_radius + f.slope * qa;  // r(s(0))
  const double a = dot(wd, wd) - f.slope * f.slope * da * da, b = 2 * (dot(w0, wd) - f.slope * da * r0),
               c = dot(w0, w0) - r0 * r0;
  const double discriminant = b * b - 4 * a * c;
  ObjectAlongRay object{k.object, k.base_radius == k.apex_radius ? "cylinder" : "cone", discriminant, {}};
  for (const double t : quadratic_roots(a, b, c, discriminant)) {
    const double s = qa + t * da;
    if (s >= 0 && s <= f.height) object.roots.push_back(t);
  }
  return object;
}

ObjectAlongRay plane_along(const Plane& p, const Vec3d& o, const Vec3d& d) {
  ObjectAlongRay object{p.object, "plane", std::nullopt, {}};
  const double nd = dot(p.normal, d);
  if (nd != 0) object.roots.push_back((p.offset - dot(p.normal, o)) / nd);
  return object;
}

// The root of the triangle's plane along the ray, if the point lies inside (barycentric, edges
// included).
std::optional<double> triangle_root(const Triangle& tri, const Vec3d& o, const Vec3d& d) {
  const Vec3d e1 = tri.v[1] - tri.v[0], e2 = tri.v[2] - tri.v[0], n = cross(e1, e2);
  const double nd = dot(n, d);
  if (nd == 0) return std::nullopt;
  const double t = dot(n, tri.v[0] - o) / nd;
  const Vec3d p = o + d * t - tri.v[0];
  const double nn = dot(n, n);
  const double beta = dot(cross(p, e2), n) / nn, gamma = dot(cross(e1, p), n) / nn;
  if (beta < 0 || gamma < 0 || beta + gamma > 1) return std::nullopt;
  return t;
}

Vec3d normal_at(const Scene& scene, std::uint32_t id, const Vec3d& point) {
  for (const auto& s : scene.spheres)
    if (s.object == id) return normalize(point - s.center);
  for (const auto& p : scene.planes)
    if (p.object == id) return p.normal;
  for (const auto& k : scene.cones)
    if (k.object == id) {
      const ConeFrame f = frame_of(k);
      const Vec3d q = point - k.base;
      const double s = dot(q, f.axis);
      const Vec3d w = q - f.axis * s;
      return normalize(w - f.axis * ((k.base_radius + f.slope * s) * f.slope));  // the quadric's gradient
    }
  // A triangle: the one of the object's triangles the point lies on (nearest to its plane).
  double best = INFINITY;
  Vec3d normal{0, 0, 1};
  for (const auto& tri : scene.triangles) {
    if (tri.object != id) continue;
    const Vec3d n = normalize(cross(tri.v[1] - tri.v[0], tri.v[2] - tri.v[0]));
    const double off = std::abs(dot(n, point - tri.v[0]));
    if (off < best) best = off, normal = n;
  }
  return normal;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string vector_text(const Vec3d& v) { return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")"; }

}  // namespace

std::optional<double> ObjectAlongRay::hit_root() const {
  for (const double t : roots)
    if (t > 0) return t;
  return std::nullopt;
}

UserRay cast_user_ray(const Scene& scene, const Vec3d& origin, const Vec3d& direction) {
  std::map<std::uint32_t, ObjectAlongRay> by_id;
  for (const auto& s : scene.spheres) by_id[s.object] = sphere_along(s, origin, direction);
  for (const auto& k : scene.cones) by_id[k.object] = cone_along(k, origin, direction);
  for (const auto& p : scene.planes) by_id[p.object] = plane_along(p, origin, direction);
  for (const auto& tri : scene.triangles) {
    auto [it, first] = by_id.try_emplace(tri.object, ObjectAlongRay{tri.object, "triangle", std::nullopt, {}});
    if (!first) it->second.kind = "polygon";  // an NFF polygon: several triangles, one id
    if (const auto t = triangle_root(tri, origin, direction)) it->second.roots.push_back(*t);
  }
  UserRay ray{origin, direction, {}, std::nullopt};
  for (auto& [id, object] : by_id) {
    std::sort(object.roots.begin(), object.roots.end());
    if (object.kind == "polygon")  // a root on an edge two triangles share counts once
      object.roots.erase(std::unique(object.roots.begin(), object.roots.end()), object.roots.end());
    if (const auto t = object.hit_root(); t && (!ray.hit || *t < ray.hit->t)) ray.hit = UserRayHit{id, *t, {}, {}};
    ray.objects.push_back(std::move(object));
  }
  if (ray.hit) {
    ray.hit->point = origin + direction * ray.hit->t;
    ray.hit->normal = normal_at(scene, ray.hit->id, ray.hit->point);
  }
  return ray;
}

void write_json(JsonWriter& json, const UserRay& ray) {
  json.begin_object()
      .key("origin")
      .value(ray.origin)
      .key("direction")
      .value(ray.direction)
      .key("objects")
      .begin_array();
  for (const auto& object : ray.objects) {
    json.begin_object().key("id").value(static_cast<long long>(object.id)).key("kind").value(object.kind);
    json.key("discriminant");
    if (object.discriminant)
      json.value(*object.discriminant);
    else
      json.null();
    json.key("roots").value(object.roots).key("hit").value(object.hit_root().has_value()).end_object();
  }
  json.end_array().key("hit");
  if (ray.hit)
    json.begin_object()
        .key("id")
        .value(static_cast<long long>(ray.hit->id))
        .key("t")
        .value(ray.hit->t)
        .key("point")
        .value(ray.hit->point)
        .key("normal")
        .value(ray.hit->normal)
        .end_object();
  else
    json.null();
  json.end_object();
}

std::string describe(const UserRay& ray) {
  std::string text =
      "ray p(t) = o + t d, o = " + vector_text(ray.origin) + ", d = " + vector_text(ray.direction) + "\n";
  for (const auto& object : ray.objects) {
    text += "object " + std::to_string(object.id) + " (" + object.kind + "): ";
    if (object.discriminant) text += "discriminant B^2 - 4AC = " + number(*object.discriminant) + ", ";
    if (object.roots.empty()) {
      text += "no roots";
    } else {
      text += object.roots.size() == 1 ? "root t =" : "roots t =";
      for (std::size_t i = 0; i < object.roots.size(); ++i) text += (i ? ", " : " ") + number(object.roots[i]);
    }
    const auto hit = object.hit_root();
    text += hit ? "; hit at t = " + number(*hit) + "\n" : "; no hit (no root > 0)\n";
  }
  if (ray.hit)
    text += "closest hit: object " + std::to_string(ray.hit->id) + " at t = " + number(ray.hit->t) + ", point " +
            vector_text(ray.hit->point) + ", normal " + vector_text(ray.hit->normal) + "\n";
  else
    text += "closest hit: none\n";
  return text;
}

}  // namespace cglab::raytrace
