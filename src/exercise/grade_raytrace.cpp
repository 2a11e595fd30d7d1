// The raytrace battery (Assignment 4): ray/sphere, ray/plane and ray/triangle hits against
// raytrace/primitives.h (hit or miss must agree, t to 1e-6); the illumination equation with
// shadows at a surface point against the tracer's equation (raytrace/tracer_shading.h: ka·Ia plus,
// per light the point faces and no object hides, Il·(kd·N·L + ks·max(0, R·V)^n)), to 1e-6 per
// channel; the mirror and refracted directions against the tracer's formulas, to 1e-6.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "exercise/grader.h"
#include "exercise/raytrace_exercise.h"
#include "raytrace/primitives.h"
#include "raytrace/scene.h"

namespace cglab::exercise {
namespace {

using raytrace::Ray;

Vec3d get3(const std::vector<double>& v, std::size_t at) { return {v[at], v[at + 1], v[at + 2]}; }

// The occluders and lights of a shading case.
using Occluders = ShadingScene;

struct Surface {
  Vec3d point, normal, eye;
  raytrace::Material material;
  Vec3d ambient;
  ShadingPoint shading() const { return {point, normal, normalize(eye - point), material, ambient}; }
};

enum class Shape { sphere, plane, triangle };
const char* shape_name(Shape s) { return s == Shape::sphere ? "sphere" : s == Shape::plane ? "plane" : "triangle"; }

struct HitCase {
  Shape shape;
  Ray ray;
  double values[9];  // sphere: c, r; plane: n, d; triangle: v0, v1, v2
};

bool reference_hit(const HitCase& c, double* t) {
  const double* v = c.values;
  if (c.shape == Shape::sphere) return raytrace::intersect_sphere({v[0], v[1], v[2]}, v[3], c.ray, 0, INFINITY, t);
  if (c.shape == Shape::plane) return raytrace::intersect_plane({v[0], v[1], v[2]}, v[3], c.ray, 0, INFINITY, t);
  const Vec3d v0{v[0], v[1], v[2]}, v1{v[3], v[4], v[5]}, v2{v[6], v[7], v[8]};
  double u = 0, w = 0;
  return raytrace::intersect_triangle(v0, v1 - v0, v2 - v0, c.ray, 0, INFINITY, t, &u, &w);
}

void check_hit(StudentCalls& student, const HitCase& c) {
  std::vector<double> arguments;
  append_ray(arguments, c.ray);
  const std::size_t count = c.shape == Shape::triangle ? 9 : 4;
  arguments.insert(arguments.end(), c.values, c.values + count);
  const char* function = c.shape == Shape::sphere  ? "intersect_sphere"
                         : c.shape == Shape::plane ? "intersect_plane"
                                                   : "intersect_triangle";
  const auto out = student.call(function, std::move(arguments));
  double t = 0;
  const bool hit = reference_hit(c, &t);
  const std::string ray = "the ray from " + vec_text(c.ray.origin) + " along " + vec_text(c.ray.direction);
  if ((out[0] != 0) != hit)
    throw CaseFailure{ray + (out[0] != 0 ? " hits the " : " misses the ") + shape_name(c.shape) +
                      (hit ? ", the rule gives a hit at t = " + number_text(t)
                           : std::string(", the rule gives a miss (no root with t > 0)")) +
                      (out[0] != 0 ? " (student's t = " + number_text(out[1]) + ")" : "")};
  if (hit && !close_enough(out[1], t, kRaytraceTolerance))
    throw CaseFailure{ray + " hits the " + shape_name(c.shape) + " at t = " + number_text(out[1]) +
                      ", the rule gives the closest t > 0: " + number_text(t)};
}

void check_shade(StudentCalls& student, const Occluders& scene, const Surface& s) {
  std::vector<double> arguments;
  append_shading(arguments, s.shading(), shading_scene_arguments(scene));
  const Vec3d got = get3(student.call("illuminate", std::move(arguments)), 0);
  std::vector<std::string> notes;
  const Vec3d want = reference_illumination(scene, s.shading(), &notes);
  if (!close_vectors(got, want)) {
    std::string why;
    for (const auto& n : notes) why += (why.empty() ? "" : "; ") + n;
    throw CaseFailure{"the colour at " + vec_text(s.point) + " is " + vec_text(got) + ", the rule gives " +
                      vec_text(want) + ": ka Ia = " + vec_text(s.material.ka * s.ambient) + (why.empty() ? "" : "; ") +
                      why};
  }
}

void check_direction(StudentCalls& student, const Vec3d& d, const Vec3d& n, double eta, bool refract) {
  std::vector<double> arguments;
  append_vec(arguments, d);
  append_vec(arguments, n);
  const std::string setting = "d = " + vec_text(d) + ", n = " + vec_text(n);
  if (!refract) {
    const Vec3d got = get3(student.call("reflect", std::move(arguments)), 0), want = reference_reflect(d, n);
    if (!close_vectors(got, want))
      throw CaseFailure{"reflect(" + setting + ") is " + vec_text(got) +
                        ", the rule gives d + 2(-d.n) n = " + vec_text(want)};
    return;
  }
  arguments.push_back(eta);
  const auto out = student.call("refract", std::move(arguments));
  Vec3d want;
  const bool exists = reference_refract(d, n, eta, &want);
  const std::string call = "refract(" + setting + ", eta = " + number_text(eta) + ")";
  if ((out[0] != 0) == exists)
    throw CaseFailure{call + (exists
                                  ? " reports total internal reflection, the rule refracts to " + vec_text(want)
                                  : " refracts, the rule gives total internal reflection (1 - eta^2 (1 - cos^2) < 0)")};
  if (exists && !close_vectors(get3(out, 1), want))
    throw CaseFailure{call + " is " + vec_text(get3(out, 1)) + ", the rule gives " + vec_text(want)};
}

void add_hit(std::vector<GradeCase>& cases, std::string name, HitCase c) {
  cases.push_back({std::move(name), 1, [c](StudentCalls& s) { check_hit(s, c); }});
}
void add_shade(std::vector<GradeCase>& cases, std::string name, Occluders scene, Surface surface) {
  cases.push_back({std::move(name), 1, [scene, surface](StudentCalls& s) { check_shade(s, scene, surface); }});
}
void add_direction(std::vector<GradeCase>& cases, std::string name, Vec3d d, Vec3d n, double eta, bool refract) {
  cases.push_back({std::move(name), 1, [=](StudentCalls& s) { check_direction(s, d, n, eta, refract); }});
}

HitCase sphere_case(Vec3d o, Vec3d d, Vec3d c, double r) { return {Shape::sphere, {o, d}, {c.x, c.y, c.z, r}}; }
HitCase plane_case(Vec3d o, Vec3d d, Vec3d n, double offset) { return {Shape::plane, {o, d}, {n.x, n.y, n.z, offset}}; }
HitCase triangle_case(Vec3d o, Vec3d d, Vec3d a, Vec3d b, Vec3d c) {
  return {Shape::triangle, {o, d}, {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z}};
}

raytrace::Sphere sphere(Vec3d c, double r) { return {c, r, 0, 0}; }
raytrace::Plane plane(Vec3d n, double d) { return {n, d, 0, 0}; }
raytrace::Material material(Vec3d ka, Vec3d kd, Vec3d ks, double shininess) {
  raytrace::Material m;
  m.ka = ka, m.kd = kd, m.ks = ks, m.shininess = shininess;
  return m;
}

void spec_cases(std::vector<GradeCase>& cases) {
  add_hit(cases, "sphere 1 (hit from outside)", sphere_case({0, 0, 0}, {0, 0, -1}, {0, 0, -5}, 1));
  add_hit(cases, "sphere 2 (the ray starts inside)", sphere_case({0, 0, -5}, {0.2, 0.1, -1}, {0, 0, -5}, 1.5));
  add_hit(cases, "sphere 3 (behind the ray)", sphere_case({0, 0, 0}, {0, 0, 1}, {0, 0, -5}, 1));
  add_hit(cases, "sphere 4 (a miss)", sphere_case({0, 0, 0}, {0, 1, -1}, {0, -2, -5}, 1));
  add_hit(cases, "sphere 5 (direction not unit)", sphere_case({1, 2, 3}, {0, -2, -8}, {1, 0, -5}, 2));
  add_hit(cases, "plane 1 (hit)", plane_case({0, 2, 0}, {0.3, -1, -0.5}, {0, 1, 0}, 0));
  add_hit(cases, "plane 2 (parallel)", plane_case({0, 2, 0}, {1, 0, 0}, {0, 1, 0}, 0));
  add_hit(cases, "plane 3 (behind the ray)", plane_case({0, 2, 0}, {0, 1, 0}, {0, 1, 0}, 0));
  add_hit(cases, "plane 4 (from below, offset plane)", plane_case({1, -3, 2}, {0, 2, 0.5}, {0, 1, 0}, 1.5));
  const Vec3d a{-1, -1, -4}, b{2, -1, -4}, c{0, 2, -4};
  add_hit(cases, "triangle 1 (hit inside)", triangle_case({0, 0, 0}, {0, 0, -1}, a, b, c));
  add_hit(cases, "triangle 2 (outside the edges)", triangle_case({0, 0, 0}, {1, 0.9, -1}, a, b, c));
  add_hit(cases, "triangle 3 (from the back side)", triangle_case({0.2, 0.1, -8}, {0, 0, 1}, a, b, c));
  add_hit(cases, "triangle 4 (behind the ray)", triangle_case({0, 0, 0}, {0, 0, 1}, a, b, c));

  const Surface floor{{0.5, 0, 0.5},
                      {0, 1, 0},
                      {0, 3, 8},
                      material({0.1, 0.1, 0.1}, {0.6, 0.5, 0.4}, {0.4, 0.4, 0.4}, 20),
                      {0.2, 0.2, 0.2}};
  Occluders open;
  open.planes = {plane({0, 1, 0}, 0)};
  open.lights = {{{2, 6, 3}, {1, 1, 1}}};
  Surface diffuse_only = floor;
  diffuse_only.material.ks = {0, 0, 0};
  add_shade(cases, "shade 1 (one light, diffuse only)", open, diffuse_only);
  add_shade(cases, "shade 2 (one light, diffuse and specular)", open, floor);
  Occluders hidden = open;
  hidden.lights = {{{0.5, 6, 0.5}, {1, 1, 1}}};
  hidden.spheres = {sphere({0.5, 3, 0.5}, 1)};
  Surface under = floor;
  under.eye = {0.5, 2, 3};
  add_shade(cases, "shade 3 (the light hidden by a sphere)", hidden, under);
  Occluders two = hidden;
  two.lights.push_back({{-4, 5, 2}, {0.5, 0.6, 0.7}});
  add_shade(cases, "shade 4 (two lights, one hidden)", two, under);
  Occluders behind = open;
  behind.lights = {{{1, -4, 0}, {1, 1, 1}}};
  add_shade(cases, "shade 5 (the light behind the surface: ambient only)", behind, floor);
  Occluders beyond = open;
  beyond.lights = {{{0.5, 2, 0.5}, {1, 1, 1}}};
  beyond.spheres = {sphere({0.5, 4, 0.5}, 1)};
  add_shade(cases, "shade 6 (a sphere beyond the light casts no shadow)", beyond, under);
  Occluders roof = open;
  roof.lights = {{{0, 5, 0}, {0.9, 0.9, 0.9}}};
  roof.triangles = {raytrace::Triangle{{{-2, 2, -2}, {2, 2, -2}, {0, 2, 3}}, {}, false, 0, 0}};
  add_shade(cases, "shade 7 (the light hidden by a triangle)", roof, under);
  Occluders ball = hidden;
  ball.lights = {{{3, 8, 1}, {1, 1, 1}}};
  const Surface top{{0.5, 4, 0.5}, {0, 1, 0}, {0, 6, 8}, floor.material, floor.ambient};
  add_shade(cases, "shade 8 (the top of a sphere, its own surface must not shadow it)", ball, top);

  add_direction(cases, "reflect 1 (45 degrees)", normalize(Vec3d{1, -1, 0}), {0, 1, 0}, 1, false);
  add_direction(cases, "reflect 2 (tilted normal)", normalize(Vec3d{0.3, -0.8, -0.5}), normalize(Vec3d{0.2, 1, 0.1}), 1,
                false);
  add_direction(cases, "refract 1 (into glass)", normalize(Vec3d{1, -1, 0}), {0, 1, 0}, 1 / 1.5, true);
  add_direction(cases, "refract 2 (out of glass)", normalize(Vec3d{0.3, -1, 0.1}), {0, 1, 0}, 1.5, true);
  add_direction(cases, "refract 3 (total internal reflection)", normalize(Vec3d{1, -0.5, 0}), {0, 1, 0}, 1.5, true);
}

Vec3d random_unit(Rng& rng) {
  for (;;) {
    const Vec3d v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double l = length(v);
    if (l > 0.2 && l <= 1) return v / l;
  }
}

void random_cases(std::vector<GradeCase>& cases, Rng& rng) {
  for (int i = 1; i <= 4; ++i) {
    // Aim at a point well inside or well outside the silhouette, never grazing.
    const Vec3d c{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-12, -4)};
    const double r = rng.uniform(0.5, 2);
    const Vec3d aim = c + random_unit(rng) * (r * (i % 2 ? 0.6 : 1.6));
    add_hit(cases, "random sphere " + std::to_string(i), sphere_case({0, 0, 0}, aim * rng.uniform(0.2, 2), c, r));
    const Vec3d n = random_unit(rng);
    add_hit(cases, "random plane " + std::to_string(i),
            plane_case({rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)}, random_unit(rng), n,
                       rng.uniform(-3, 3)));
    const Vec3d a{rng.uniform(-3, 3), rng.uniform(-3, 3), -6}, b{rng.uniform(-3, 3), rng.uniform(-3, 3), -5},
        d{rng.uniform(-3, 3), rng.uniform(-3, 3), -7};
    const double wa = rng.uniform(0.05, 1), wb = rng.uniform(0.05, 1), wd = rng.uniform(0.05, 1) + (i % 2 ? 0 : -1.5);
    const Vec3d target = (a * wa + b * wb + d * wd) / (wa + wb + wd);
    add_hit(cases, "random triangle " + std::to_string(i), triangle_case({0, 0, 0}, target, a, b, d));
  }
  for (int i = 1; i <= 3; ++i) {
    Occluders scene;
    scene.planes = {plane({0, 1, 0}, 0)};
    scene.lights = {{{rng.uniform(-5, 5), rng.uniform(4, 8), rng.uniform(-5, 5)}, {1, 1, 1}},
                    {{rng.uniform(-5, 5), rng.uniform(4, 8), rng.uniform(-5, 5)}, {0.4, 0.5, 0.6}}};
    scene.spheres = {sphere({rng.uniform(-2, 2), rng.uniform(1.5, 3), rng.uniform(-2, 2)}, rng.uniform(0.5, 1.2))};
    const Surface s{{rng.uniform(-1, 1), 0, rng.uniform(-1, 1)},
                    {0, 1, 0},
                    {rng.uniform(-3, 3), rng.uniform(2, 5), 8},
                    material({0.1, 0.1, 0.1}, {rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)},
                             {0.5, 0.5, 0.5}, rng.uniform(1, 50)),
                    {0.2, 0.2, 0.2}};
    add_shade(cases, "random shade " + std::to_string(i), scene, s);
  }
  for (int i = 1; i <= 3; ++i) {
    const Vec3d n = random_unit(rng);
    Vec3d d = random_unit(rng);
    if (dot(d, n) > 0) d = -d;
    add_direction(cases, "random reflect " + std::to_string(i), d, n, 1, false);
    add_direction(cases, "random refract " + std::to_string(i), d, n, i % 2 ? 1 / 1.5 : 1.33, true);
  }
}

Vec3d line_vec(const CaseLine& line, std::size_t at) {
  return {line.number(at), line.number(at + 1), line.number(at + 2)};
}

Vec3d unit_of(const CaseLine& line, std::size_t at, const char* what) {
  const Vec3d v = line_vec(line, at);
  if (!(length(v) > 1e-12)) line.input.fail(line.line.number, std::string(what) + " is zero");
  return normalize(v);
}

bool file_case(std::vector<GradeCase>& cases, const CaseLine& line) {
  const std::string k(line.keyword());
  // The scene the next `shade` lines shade in: the lights and occluders so far.
  if (!std::any_cast<Occluders>(&line.file_state) || k == "clear") line.file_state = Occluders{};
  Occluders& scene = *std::any_cast<Occluders>(&line.file_state);
  if (k == "clear") return line.expect(1, "clear"), true;
  if (k == "hit-sphere") {
    line.expect(11, "hit-sphere OX OY OZ DX DY DZ CX CY CZ R");
    if (!(line.number(10) > 0)) line.input.fail(line.line.number, "the radius must be > 0");
    add_hit(cases, line.where() + " hit-sphere",
            sphere_case(line_vec(line, 1), line_vec(line, 4), line_vec(line, 7), line.number(10)));
    return true;
  }
  if (k == "hit-plane") {
    line.expect(11, "hit-plane OX OY OZ DX DY DZ NX NY NZ D");
    const Vec3d n = line_vec(line, 7);
    const double scale = length(n);
    if (!(scale > 1e-12)) line.input.fail(line.line.number, "the normal is zero");
    add_hit(cases, line.where() + " hit-plane",
            plane_case(line_vec(line, 1), line_vec(line, 4), n / scale, line.number(10) / scale));
    return true;
  }
  if (k == "hit-triangle") {
    line.expect(16, "hit-triangle OX OY OZ DX DY DZ X0 Y0 Z0 X1 Y1 Z1 X2 Y2 Z2");
    add_hit(
        cases, line.where() + " hit-triangle",
        triangle_case(line_vec(line, 1), line_vec(line, 4), line_vec(line, 7), line_vec(line, 10), line_vec(line, 13)));
    return true;
  }
  if (k == "reflect" || k == "refract") {
    const bool refract = k == "refract";
    line.expect(refract ? 8 : 7, refract ? "refract DX DY DZ NX NY NZ ETA" : "reflect DX DY DZ NX NY NZ");
    const Vec3d d = unit_of(line, 1, "d"), n = unit_of(line, 4, "n");
    if (dot(d, n) >= 0) line.input.fail(line.line.number, "n must face against d (d . n < 0)");
    const double eta = refract ? line.number(7) : 1;
    if (!(eta > 0)) line.input.fail(line.line.number, "eta must be > 0");
    add_direction(cases, line.where() + " " + k, d, n, eta, refract);
    return true;
  }
  if (k == "light") {
    line.expect(7, "light X Y Z R G B");
    scene.lights.push_back({line_vec(line, 1), line_vec(line, 4)});
    return true;
  }
  if (k == "sphere") {
    line.expect(5, "sphere CX CY CZ R");
    if (!(line.number(4) > 0)) line.input.fail(line.line.number, "the radius must be > 0");
    scene.spheres.push_back(sphere(line_vec(line, 1), line.number(4)));
    return true;
  }
  if (k == "plane") {
    line.expect(5, "plane NX NY NZ D");
    const Vec3d n = line_vec(line, 1);
    if (!(length(n) > 1e-12)) line.input.fail(line.line.number, "the normal is zero");
    scene.planes.push_back(plane(normalize(n), line.number(4) / length(n)));
    return true;
  }
  if (k == "triangle") {
    line.expect(10, "triangle X0 Y0 Z0 X1 Y1 Z1 X2 Y2 Z2");
    scene.triangles.push_back({{line_vec(line, 1), line_vec(line, 4), line_vec(line, 7)}, {}, false, 0, 0});
    return true;
  }
  if (k == "shade") {
    line.expect(23, "shade PX PY PZ NX NY NZ EYE_X EYE_Y EYE_Z KA(3) KD(3) KS(3) SHININESS IA(3)");
    const Surface s{line_vec(line, 1), unit_of(line, 4, "the normal"), line_vec(line, 7),
                    material(line_vec(line, 10), line_vec(line, 13), line_vec(line, 16), line.number(19)),
                    line_vec(line, 20)};
    if (s.material.shininess < 0) line.input.fail(line.line.number, "the shininess must be >= 0");
    add_shade(cases, line.where() + " shade", scene, s);
    return true;
  }
  return false;
}

}  // namespace

const LabBattery& raytrace_battery() {
  static const LabBattery battery{
      spec_cases, random_cases, file_case,
      "hit-sphere hit-plane hit-triangle reflect refract light sphere plane triangle shade clear"};
  return battery;
}

}  // namespace cglab::exercise
