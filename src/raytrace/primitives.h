// Ray/primitive intersection, in double precision: sphere (the numerically robust form of Ray
// Tracing Gems ch. 7), plane, triangle (Möller–Trumbore), and NFF cone/cylinder. Each returns the
// smallest root in the open interval (t_min, t_max). Written inline: they are the inner loop.
#pragma once

#include <cmath>

#include "raytrace/ray.h"

namespace cglab::raytrace {

// Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller): with f = o − c, the discriminant is
// computed as r² − |f − (f·d/d·d) d|² (a squared distance from the center to the line) instead of
// b² − 4ac, which cancels catastrophically for far spheres; and the two roots come from
// q = b' + sign(b')·√(a·Δ): t0 = c/q, t1 = q/a, so neither suffers cancellation.
inline bool intersect_sphere(const Vec3d& center, double radius, const Ray& ray, double t_min, double t_max,
                             double* t_out) {
  const Vec3d f = ray.origin - center;
  const double a = dot(ray.direction, ray.direction);
  const double b = -dot(f, ray.direction);  // b' = −f·d
  const Vec3d l = f + ray.direction * (b / a);
  const double r2 = radius * radius;
  const double disc = r2 - dot(l, l);
  if (disc < 0) return false;
  const double c = dot(f, f) - r2;
  const double q = b + std::copysign(std::sqrt(a * disc), b);
  double t0 = c / q, t1 = q / a;
  if (q == 0) t0 = t1 = 0;  // origin on the sphere with the ray tangent: both roots 0
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > t_min && t0 < t_max) {
    *t_out = t0;
    return true;
  }
  if (t1 > t_min && t1 < t_max) {
    *t_out = t1;
    return true;
  }
  return false;
}

// Points p with n·p = offset (n unit). A ray in the plane or parallel to it misses.
inline bool intersect_plane(const Vec3d& normal, double offset, const Ray& ray, double t_min, double t_max,
                            double* t_out) {
  const double denom = dot(normal, ray.direction);
  if (denom == 0) return false;
  const double t = (offset - dot(normal, ray.origin)) / denom;
  if (!(t > t_min && t < t_max)) return false;
  *t_out = t;
  return true;
}

// Möller–Trumbore with e1 = v1 − v0, e2 = v2 − v0; two-sided. (u, v) are the barycentrics of v1, v2.
// The barycentric tests compare the numerators u·det and v·det with det (sign folded in), so a
// miss — nearly every test in a leaf — costs no division; only a candidate hit divides.
inline bool intersect_triangle(const Vec3d& v0, const Vec3d& e1, const Vec3d& e2, const Ray& ray, double t_min,
                               double t_max, double* t_out, double* u_out, double* v_out) {
  const Vec3d p = cross(ray.direction, e2);
  const double det = dot(e1, p);
  if (det == 0) return false;
  const double sign = det > 0 ? 1.0 : -1.0, size = std::abs(det);
  const Vec3d s = ray.origin - v0;
  const double u_det = dot(s, p) * sign;
  if (u_det < 0 || u_det > size) return false;
  const Vec3d q = cross(s, e1);
  const double v_det = dot(ray.direction, q) * sign;
  if (v_det < 0 || u_det + v_det > size) return false;
  const double inv = 1.0 / det;
  const double t = dot(e2, q) * inv;
  const double u = u_det * sign * inv, v = v_det * sign * inv;
  if (!(t > t_min && t < t_max)) return false;
  *t_out = t;
  *u_out = u;
  *v_out = v;
  return true;
}

// Open cone (or cylinder) between the disk (base, base_radius) and the disk (apex, apex_radius),
// both perpendicular to the axis. Points with |perp|² = r(s)², r(s) = rb + k·s, s ∈ [0, h] along
// the unit axis w: a quadratic in t, solved without cancellation.
inline bool intersect_cone(const Vec3d& base, double base_radius, const Vec3d& axis, double height, double slope,
                           const Ray& ray, double t_min, double t_max, double* t_out) {
  const Vec3d co = ray.origin - base;
  const double dw = dot(ray.direction, axis), cw = dot(co, axis);
  const Vec3d dp = ray.direction - axis * dw, cp = co - axis * cw;
  const double r0 = base_radius + slope * cw;  // radius at the origin's axial position
  const double a = dot(dp, dp) - slope * slope * dw * dw;
  const double b = dot(cp, dp) - slope * r0 * dw;  // half of B
  const double c = dot(cp, cp) - r0 * r0;
  double roots[2];
  int count = 0;
  if (a == 0) {
    if (b == 0) return false;
    roots[count++] = -c / (2 * b);
  } else {
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    if (q == 0) {
      roots[count++] = 0;
    } else {
      roots[0] = q / a;
      roots[1] = c / q;
      if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
      count = 2;
    }
  }
  for (int i = 0; i < count; ++i) {
    const double t = roots[i];
    if (!(t > t_min && t < t_max)) continue;
    const double s = cw + t * dw;
    if (s < 0 || s > height) continue;
    if (base_radius + slope * s < 0) continue;  // the other nappe of the double cone
    *t_out = t;
    return true;
  }
  return false;
}

// Outward unit normal of the cone surface at a point p on it.
inline Vec3d cone_normal(const Vec3d& base, const Vec3d& axis, double slope, const Vec3d& p) {
  const Vec3d q = p - base;
  const Vec3d radial = normalize(q - axis * dot(q, axis));
  return normalize(radial - axis * slope);
}

}  // namespace cglab::raytrace
