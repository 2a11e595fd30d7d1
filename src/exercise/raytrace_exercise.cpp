// See raytrace_exercise.h. The rule of illuminate is the tracer's equation (raytrace/tracer.h),
// with every occluder tested one by one (the exercise's shadow test has no acceleration structure).
#include "exercise/raytrace_exercise.h"

#include <algorithm>
#include <cmath>

#include "exercise/grader.h"
#include "raytrace/primitives.h"

namespace cglab::exercise {

void append_vec(std::vector<double>& out, const Vec3d& v) { out.insert(out.end(), {v.x, v.y, v.z}); }

void append_ray(std::vector<double>& out, const raytrace::Ray& ray) {
  append_vec(out, ray.origin);
  append_vec(out, ray.direction);
}

void append_sphere(std::vector<double>& out, const raytrace::Sphere& sphere) {
  append_vec(out, sphere.center);
  out.push_back(sphere.radius);
}

void append_plane(std::vector<double>& out, const raytrace::Plane& plane) {
  append_vec(out, plane.normal);
  out.push_back(plane.offset);
}

void append_triangle(std::vector<double>& out, const raytrace::Triangle& triangle) {
  for (const Vec3d& v : triangle.v) append_vec(out, v);
}

std::vector<double> shading_scene_arguments(const ShadingScene& scene) {
  std::vector<double> out;
  out.push_back(double(scene.lights.size()));
  for (const auto& l : scene.lights) append_vec(out, l.position), append_vec(out, l.intensity);
  out.push_back(double(scene.spheres.size()));
  for (const auto& o : scene.spheres) append_sphere(out, o);
  out.push_back(double(scene.planes.size()));
  for (const auto& o : scene.planes) append_plane(out, o);
  out.push_back(double(scene.triangles.size()));
  for (const auto& o : scene.triangles) append_triangle(out, o);
  return out;
}

void append_shading(std::vector<double>& out, const ShadingPoint& s, const std::vector<double>& scene_arguments) {
  append_vec(out, s.point);
  append_vec(out, s.normal);
  append_vec(out, s.view);
  append_vec(out, s.material.ka);
  append_vec(out, s.material.kd);
  append_vec(out, s.material.ks);
  out.push_back(s.material.shininess);
  append_vec(out, s.ambient);
  out.insert(out.end(), scene_arguments.begin(), scene_arguments.end());
}

namespace {

bool occluded(const ShadingScene& scene, const raytrace::Ray& ray) {
  double t = 0, u = 0, v = 0;
  for (const auto& s : scene.spheres)
    if (raytrace::intersect_sphere(s.center, s.radius, ray, 0, 1, &t)) return true;
  for (const auto& p : scene.planes)
    if (raytrace::intersect_plane(p.normal, p.offset, ray, 0, 1, &t)) return true;
  for (const auto& tri : scene.triangles)
    if (raytrace::intersect_triangle(tri.v[0], tri.v[1] - tri.v[0], tri.v[2] - tri.v[0], ray, 0, 1, &t, &u, &v))
      return true;
  return false;
}

}  // namespace

Vec3d reference_illumination(const ShadingScene& scene, const ShadingPoint& s, std::vector<std::string>* notes) {
  const raytrace::Material& m = s.material;
  Vec3d color = m.ka * s.ambient;
  const Vec3d origin = s.point + s.normal * (1e-7 * std::max(1.0, length(s.point)));
  const auto note = [notes](std::string text) {
    if (notes) notes->push_back(std::move(text));
  };
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const auto& light = scene.lights[i];
    const Vec3d to_light = light.position - s.point;
    if (!(dot(s.normal, to_light) > 0)) {
      note("light " + std::to_string(i) + " is behind the surface");
      continue;
    }
    if (occluded(scene, raytrace::Ray{origin, light.position - origin})) {
      note("light " + std::to_string(i) + " is hidden (shadow)");
      continue;
    }
    const Vec3d l = normalize(to_light);
    const double nl = dot(s.normal, l);
    const Vec3d r = s.normal * (2 * nl) - l;
    const double rv = std::max(0.0, dot(r, s.view));
    color += light.intensity * (m.kd * nl + m.ks * std::pow(rv, m.shininess));
    note("light " + std::to_string(i) + " counts (N.L = " + number_text(nl) + ", R.V = " + number_text(rv) + ")");
  }
  return color;
}

Vec3d reference_reflect(const Vec3d& d, const Vec3d& n) { return d + n * (2 * -dot(d, n)); }

bool reference_refract(const Vec3d& d, const Vec3d& n, double eta, Vec3d* out) {
  const double cos_i = -dot(d, n);
  const double k = 1 - eta * eta * (1 - cos_i * cos_i);
  if (k < 0) return false;
  *out = d * eta + n * (eta * cos_i - std::sqrt(k));
  return true;
}

bool close_vectors(const Vec3d& a, const Vec3d& b) {
  return close_enough(a.x, b.x, kRaytraceTolerance) && close_enough(a.y, b.y, kRaytraceTolerance) &&
         close_enough(a.z, b.z, kRaytraceTolerance);
}

}  // namespace cglab::exercise
