// Assignment 4's exercise on both sides of the child process (docs/exercises.md): the packed
// arguments of the intersections, illuminate, reflect and refract (include/cglab/exercise.h, in
// runner_main.cpp's order), and the rule each is checked against — the illumination equation with
// shadows (ka·Ia plus, per light the point faces and no object hides, Il·(kd·N·L +
// ks·max(0, R·V)^n)), the mirror and Snell directions. The grader checks one call of each
// (grade_raytrace.cpp); the ray-casting lab calls them for every ray of its image and falls back
// to these rules for the functions a student has not written.
#pragma once

#include <string>
#include <vector>

#include "core/math/vec.h"
#include "raytrace/ray.h"
#include "raytrace/scene.h"

namespace cglab::exercise {

// exercise_functions(Lab::raytrace) order.
enum RaytraceFunction : int {
  kIntersectSphere = 0,
  kIntersectPlane = 1,
  kIntersectTriangle = 2,
  kIlluminate = 3,
  kReflect = 4,
  kRefract = 5
};

// The lights and the objects that may cast shadows in one illuminate call (cglab_shading's lists).
struct ShadingScene {
  std::vector<raytrace::Sphere> spheres;
  std::vector<raytrace::Plane> planes;
  std::vector<raytrace::Triangle> triangles;
  std::vector<raytrace::Light> lights;
};

// The surface point of one illuminate call: the normal unit and facing the viewer, the view
// direction unit from the point toward the viewer.
struct ShadingPoint {
  Vec3d point, normal, view;
  raytrace::Material material;
  Vec3d ambient;
};

void append_vec(std::vector<double>& out, const Vec3d& v);
void append_ray(std::vector<double>& out, const raytrace::Ray& ray);
// The object after the ray in an intersection call.
void append_sphere(std::vector<double>& out, const raytrace::Sphere& sphere);
void append_plane(std::vector<double>& out, const raytrace::Plane& plane);
void append_triangle(std::vector<double>& out, const raytrace::Triangle& triangle);
// The scene's part of illuminate's arguments (after the point's): made once, appended per call.
std::vector<double> shading_scene_arguments(const ShadingScene& scene);
void append_shading(std::vector<double>& out, const ShadingPoint& point, const std::vector<double>& scene_arguments);

// The rule's colour at the point, and why each light counts or not ("light 0 is hidden
// (shadow)"), for the report; `notes` may be null.
Vec3d reference_illumination(const ShadingScene& scene, const ShadingPoint& point, std::vector<std::string>* notes);
// d unit, n unit facing against d.
Vec3d reference_reflect(const Vec3d& d, const Vec3d& n);
// false: total internal reflection.
bool reference_refract(const Vec3d& d, const Vec3d& n, double eta, Vec3d* refracted);

// The tolerance of colours, directions and t (relative, grader.h's close_enough).
constexpr double kRaytraceTolerance = 1e-6;
bool close_vectors(const Vec3d& student, const Vec3d& reference);

}  // namespace cglab::exercise
