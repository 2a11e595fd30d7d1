// See raytrace_student.h. A row of W pixels is W eye rays: each intersection function is one
// batch of W × (objects of its kind) calls, illuminate one of the rays that hit, reflect and
// refract one each of the rays that spawn secondaries; then the same for the next depth.
#include "labs/raytrace/model/raytrace_student.h"

#include <algorithm>
#include <cmath>

#include "exercise/grader.h"
#include "exercise/wire.h"
#include "raytrace/primitives.h"
#include "raytrace/renderer.h"
#include "raytrace/tracer.h"

namespace cglab {

using namespace raytrace;
namespace ex = exercise;

namespace {

constexpr const char* kNames[] = {"intersect_sphere", "intersect_plane", "intersect_triangle",
                                  "illuminate",       "reflect",         "refract"};
constexpr int kFunctions = 6;
constexpr long long kRowMilliseconds = 2000;  // every call of one row together
constexpr std::size_t kMaxObjects = 100;
constexpr int kMaxDepth = RenderOptions{}.max_depth;  // the render's and `raytrace explain`'s

}  // namespace

struct StudentTraceNode {
  Ray ray{};
  RayKind kind = RayKind::eye;
  int depth = 1;
  bool hit = false;
  int shape = -1;  // the function that found the hit: kIntersectSphere, …
  std::uint32_t object = 0, material = 0;
  double t = INFINITY;
  Vec3d point{}, normal{}, geometric{};  // both normals facing the ray
  bool leaving = false;                  // the ray leaves the object's medium
  Vec3d local{};
  bool total_internal = false;
  struct Child {
    std::size_t index;
    Vec3d weight;
  };
  std::vector<Child> children;  // the mirror ray first
  Vec3d color{};
};

RaytraceStudent::RaytraceStudent(const std::string& library, const std::string& runner)
    : library_(std::make_unique<ex::StudentLibrary>(ex::StudentOptions{ex::Lab::raytrace, library, runner, 1024})),
      refused_(kFunctions) {}

bool RaytraceStudent::use_student(int function) {
  return broken_.empty() && unsupported_.empty() && refused_[std::size_t(function)].empty() && library_->loads() &&
         library_->has(function);
}

std::vector<std::string> RaytraceStudent::notes() const {
  const std::string all = "intersect_sphere, intersect_plane, intersect_triangle, illuminate, reflect, refract: ";
  if (!broken_.empty()) return {all + broken_};
  if (!unsupported_.empty()) return {all + "cglab's (" + unsupported_ + ")"};
  if (!library_->load_error().empty())
    return {all + "cglab's (your library cannot be used: " + library_->load_error() + ")"};
  std::vector<std::string> notes;
  for (int f = 0; f < kFunctions; ++f) {
    const std::string& refused = refused_[std::size_t(f)];
    notes.push_back(std::string(kNames[f]) + ": " + (!refused.empty() ? refused : "yours"));
  }
  return notes;
}

void RaytraceStudent::restart(const Scene& scene) {
  width_ = scene.camera.width, height_ = scene.camera.height, next_row_ = 0;
  const std::size_t pixels = std::size_t(width_) * std::size_t(height_);
  student_.assign(pixels, Vec3d{});
  reference_.assign(pixels, Vec3d{});
  state_.assign(pixels, 0);
  differing_ = 0;
  divergence_.reset();
  const std::size_t objects = scene.spheres.size() + scene.planes.size() + scene.triangles.size();
  unsupported_.clear();
  if (!scene.cones.empty())
    unsupported_ = "the scene has cones or cylinders, which the exercise has no function for";
  else if (objects > kMaxObjects)
    unsupported_ = "the scene has " + std::to_string(objects) +
                   " objects; the lab runs your functions on scenes of at most " + std::to_string(kMaxObjects) +
                   ", as every ray tests every object";
  occluders_ = {scene.spheres, scene.planes, scene.triangles, scene.lights};
  shading_scene_ = ex::shading_scene_arguments(occluders_);
}

void RaytraceStudent::advance(const Scene& scene, const Accelerator& accel, double seconds,
                              const std::function<double()>& clock) {
  const double start = clock ? clock() : 0;
  while (!done()) {
    const bool was_broken = !broken_.empty();
    deadline_ms_ = ex::monotonic_ms() + kRowMilliseconds;
    trace_row(scene, accel, height_ - 1 - next_row_);
    if (!was_broken && !broken_.empty()) {  // all again, on cglab's rules: no row mixes the two
      restart(scene);
      continue;
    }
    ++next_row_;
    if (seconds > 0 && clock && clock() - start >= seconds) break;
  }
}

std::optional<std::vector<double>> RaytraceStudent::call(int function, int count, const std::vector<double>& arguments,
                                                         std::size_t size) {
  if (count == 0 || !use_student(function)) return std::nullopt;
  ex::CallOutcome outcome = library_->call_batch(function, count, arguments, deadline_ms_);
  const bool finite =
      std::all_of(outcome.values.begin(), outcome.values.end(), [](double v) { return std::isfinite(v); });
  if (outcome.done() && finite && outcome.values.size() == std::size_t(count) * size) return outcome.values;
  using Kind = ex::CallOutcome::Kind;
  std::string& refused = refused_[std::size_t(function)];
  if (outcome.kind == Kind::missing)
    refused = "cglab's (not in your library)";
  else if (outcome.done())
    broken_ = std::string("cglab's (your ") + kNames[function] + " returned NaN or infinity; the lab stays on its own)";
  else if (outcome.kind == Kind::crashed || outcome.kind == Kind::timed_out || outcome.kind == Kind::invalid)
    broken_ = std::string("cglab's (your ") + kNames[function] + " " + outcome.describe() +
              " in a row of the image; the lab stays on its own)";
  else
    refused = "cglab's (yours: " + outcome.describe() + ")";
  return std::nullopt;
}

namespace {

StudentTraceNode secondary_node(const Ray& ray, RayKind kind, int depth) {
  StudentTraceNode node;
  node.ray = ray, node.kind = kind, node.depth = depth;
  return node;
}

// Each node of [begin, end) against each object of one kind: the student's function in one batch,
// or the rule; the closer hit kept.
template <typename Object, typename Append, typename Rule, typename Call>
void intersect_kind(const std::vector<Object>& objects, std::vector<StudentTraceNode>& nodes, std::size_t begin,
                    std::size_t end, int function, Call&& call, Append&& append, Rule&& rule) {
  if (objects.empty()) return;
  std::vector<double> arguments;
  for (std::size_t k = begin; k < end; ++k)
    for (const Object& o : objects) ex::append_ray(arguments, nodes[k].ray), append(arguments, o);
  const std::optional<std::vector<double>> out = call(function, int((end - begin) * objects.size()), arguments, 2);
  std::size_t q = 0;
  for (std::size_t k = begin; k < end; ++k)
    for (std::size_t o = 0; o < objects.size(); ++o, ++q) {
      double t = 0;
      const bool hit = out ? (*out)[2 * q] != 0 : rule(objects[o], nodes[k].ray, &t);
      if (out) t = (*out)[2 * q + 1];
      if (hit && t < nodes[k].t) {
        nodes[k].hit = true, nodes[k].t = t, nodes[k].shape = function;
        nodes[k].object = objects[o].object, nodes[k].material = objects[o].material;
      }
    }
}

}  // namespace

void RaytraceStudent::intersect(const Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end) {
  const auto call = [this](int f, int count, const std::vector<double>& a, std::size_t size) {
    return this->call(f, count, a, size);
  };
  intersect_kind(scene.spheres, nodes, begin, end, ex::kIntersectSphere, call, ex::append_sphere,
                 [](const Sphere& s, const Ray& ray, double* t) {
                   return intersect_sphere(s.center, s.radius, ray, 0, INFINITY, t);
                 });
  intersect_kind(scene.planes, nodes, begin, end, ex::kIntersectPlane, call, ex::append_plane,
                 [](const Plane& p, const Ray& ray, double* t) {
                   return intersect_plane(p.normal, p.offset, ray, 0, INFINITY, t);
                 });
  intersect_kind(scene.triangles, nodes, begin, end, ex::kIntersectTriangle, call, ex::append_triangle,
                 [](const Triangle& tri, const Ray& ray, double* t) {
                   double u = 0, v = 0;
                   return intersect_triangle(tri.v[0], tri.v[1] - tri.v[0], tri.v[2] - tri.v[0], ray, 0, INFINITY, t,
                                             &u, &v);
                 });
  // The surface at each hit, as the accelerator and the tracer make it (accelerator.h, tracer.h).
  for (std::size_t k = begin; k < end; ++k) {
    Node& n = nodes[k];
    if (!n.hit) continue;
    Vec3d p = n.ray.at(n.t), geometric{}, shading{};
    const auto find = [&n](const auto& objects) {
      return &*std::find_if(objects.begin(), objects.end(), [&n](const auto& o) { return o.object == n.object; });
    };
    if (n.shape == ex::kIntersectSphere) {
      const Sphere& s = *find(scene.spheres);
      geometric = shading = normalize(p - s.center);
      p = s.center + geometric * s.radius;
    } else if (n.shape == ex::kIntersectPlane) {
      geometric = shading = find(scene.planes)->normal;
    } else {
      const Triangle& tri = *find(scene.triangles);
      const Vec3d e1 = tri.v[1] - tri.v[0], e2 = tri.v[2] - tri.v[0], w = p - tri.v[0];
      geometric = shading = normalize(cross(e1, e2));
      if (tri.smooth) {  // the barycentrics of p
        const double d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2), d20 = dot(w, e1), d21 = dot(w, e2);
        const double den = d00 * d11 - d01 * d01;
        const double u = (d11 * d20 - d01 * d21) / den, v = (d00 * d21 - d01 * d20) / den;
        const Vec3d interpolated = normalize(tri.n[0] * (1 - u - v) + tri.n[1] * u + tri.n[2] * v);
        if (length_squared(interpolated) > 0) shading = interpolated;
      }
    }
    n.leaving = dot(geometric, n.ray.direction) > 0;
    n.geometric = n.leaving ? -geometric : geometric;
    n.normal = n.leaving ? -shading : shading;
    if (dot(n.normal, n.geometric) < 0) n.normal = n.geometric;
    n.point = p;
  }
}

void RaytraceStudent::shade(const Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end) {
  std::vector<std::size_t> hits;
  std::vector<ex::ShadingPoint> points;
  std::vector<double> arguments;
  const bool mine = use_student(ex::kIlluminate);
  for (std::size_t k = begin; k < end; ++k) {
    const Node& n = nodes[k];
    if (!n.hit) continue;
    hits.push_back(k);
    points.push_back({n.point, n.normal, n.ray.direction * (-1.0 / length(n.ray.direction)),
                      scene.materials[n.material], scene.ambient});
    if (mine) ex::append_shading(arguments, points.back(), shading_scene_);
  }
  const auto out = call(ex::kIlluminate, int(hits.size()), arguments, 3);
  for (std::size_t q = 0; q < hits.size(); ++q)
    nodes[hits[q]].local = out ? Vec3d{(*out)[3 * q], (*out)[3 * q + 1], (*out)[3 * q + 2]}
                               : ex::reference_illumination(occluders_, points[q], nullptr);
}

void RaytraceStudent::directions(const Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end) {
  std::vector<std::size_t> spawning, transmitting;
  std::vector<double> reflect_arguments, refract_arguments;
  const auto unit_direction = [](const Node& n) { return n.ray.direction * (1.0 / length(n.ray.direction)); };
  const auto eta = [&scene](const Node& n) {
    const Material& m = scene.materials[n.material];
    return n.leaving ? m.ior : 1.0 / m.ior;  // n1 / n2
  };
  for (std::size_t k = begin; k < end; ++k) {
    const Node& n = nodes[k];
    if (!n.hit || n.depth >= kMaxDepth) continue;
    const Material& m = scene.materials[n.material];
    if (!(m.reflect > 0) && !(m.transmit > 0)) continue;
    spawning.push_back(k);
    ex::append_vec(reflect_arguments, unit_direction(n));
    ex::append_vec(reflect_arguments, n.normal);
    if (m.transmit > 0) {
      transmitting.push_back(k);
      ex::append_vec(refract_arguments, unit_direction(n));
      ex::append_vec(refract_arguments, n.normal);
      refract_arguments.push_back(eta(n));
    }
  }
  const auto mirrors = call(ex::kReflect, int(spawning.size()), reflect_arguments, 3);
  const auto refracted = call(ex::kRefract, int(transmitting.size()), refract_arguments, 4);
  std::size_t t = 0;
  for (std::size_t q = 0; q < spawning.size(); ++q) {
    const std::size_t k = spawning[q];
    const Material& m = scene.materials[nodes[k].material];
    const Vec3d d = unit_direction(nodes[k]), normal = nodes[k].normal;
    const Vec3d mirror = mirrors ? Vec3d{(*mirrors)[3 * q], (*mirrors)[3 * q + 1], (*mirrors)[3 * q + 2]}
                                 : ex::reference_reflect(d, normal);
    Vec3d through{};
    bool total_internal = false;
    if (m.transmit > 0) {
      if (refracted) {
        total_internal = (*refracted)[4 * t] != 0;
        through = {(*refracted)[4 * t + 1], (*refracted)[4 * t + 2], (*refracted)[4 * t + 3]};
      } else {
        total_internal = !ex::reference_refract(d, normal, eta(nodes[k]), &through);
      }
      ++t;
    }
    nodes[k].total_internal = total_internal;
    const double mirror_weight = m.reflect + (total_internal ? m.transmit : 0);
    const Vec3d p = nodes[k].point, ng = nodes[k].geometric;
    const int depth = nodes[k].depth + 1;
    if (mirror_weight > 0) {
      nodes[k].children.push_back({nodes.size(), Vec3d(mirror_weight)});
      nodes.push_back(secondary_node({offset_point(p, ng), mirror}, RayKind::reflect, depth));
    }
    if (m.transmit > 0 && !total_internal) {
      nodes[k].children.push_back({nodes.size(), Vec3d(m.transmit)});
      nodes.push_back(secondary_node({offset_point(p, -ng), through}, RayKind::refract, depth));
    }
  }
}

void RaytraceStudent::trace_row(const Scene& scene, const Accelerator& accel, int j) {
  const std::size_t w = std::size_t(width_);
  std::vector<PixelExplanation> references(w);
  std::vector<Node> nodes(w);
  for (std::size_t i = 0; i < w; ++i) {
    references[i] = explain_pixel(scene, accel, int(i), j, 1);
    nodes[i].ray = references[i].samples.front().ray;
  }
  for (std::size_t begin = 0, end = w; begin < end; begin = end, end = nodes.size()) {
    intersect(scene, nodes, begin, end);
    shade(scene, nodes, begin, end);
    directions(scene, nodes, begin, end);
  }
  for (std::size_t k = nodes.size(); k-- > 0;) {  // children come after their parents
    Node& n = nodes[k];
    n.color = n.hit ? n.local : scene.background;
    if (n.hit)
      for (const auto& child : n.children) n.color += child.weight * nodes[child.index].color;
  }
  for (std::size_t i = 0; i < w; ++i) {
    const RayNode& r = references[i].samples.front();
    const Node& s = nodes[i];
    const std::size_t k = std::size_t(j) * w + i;
    student_[k] = s.color, reference_[k] = r.color;
    const bool hit_differs =
        r.hit != s.hit || (r.hit && (r.object != s.object || !ex::close_enough(s.t, r.t, ex::kRaytraceTolerance)));
    state_[k] = hit_differs ? 2 : !ex::close_vectors(s.color, r.color) ? 3 : 1;
    if (state_[k] == 1) continue;
    ++differing_;
    if (divergence_) continue;
    const std::string why = departure(r, nodes, i, "the eye ray")
                                .value_or("its colour is " + ex::vec_text(s.color) + ", the rule gives " +
                                          ex::vec_text(r.color) + " (the differences of its rays add up)");
    divergence_ = Divergence{int(i), j, "pixel (" + std::to_string(i) + ", " + std::to_string(j) + "): " + why,
                             references[i], tree(nodes, i)};
  }
}

namespace {

std::string hit_text(bool hit, std::uint32_t object, double t) {
  return hit ? "object " + std::to_string(object) + " at t = " + ex::number_text(t) : std::string("nothing");
}

// The tree's mirror and refracted children (under total internal reflection the transmit entry
// holds the mirror ray).
const RayNode* reference_child(const RayNode& r, RayKind kind) {
  for (const auto* secondary : {&r.reflect, &r.transmit})
    if (*secondary && (*secondary)->ray->kind == kind) return (*secondary)->ray.get();
  return nullptr;
}

}  // namespace

std::optional<std::string> RaytraceStudent::departure(const RayNode& r, const std::vector<Node>& nodes, std::size_t k,
                                                      const std::string& which) const {
  const Node& s = nodes[k];
  const std::string ray = which + " from " + ex::vec_text(s.ray.origin) + " along " + ex::vec_text(s.ray.direction);
  if (r.hit != s.hit || (r.hit && (r.object != s.object || !ex::close_enough(s.t, r.t, ex::kRaytraceTolerance)))) {
    const std::string function = s.hit ? kNames[s.shape] : "the intersections";
    return ray + " hits " + hit_text(s.hit, s.object, s.t) + " (" + function +
           "), the rule gives the closest t > 0: " + hit_text(r.hit, r.object, r.t);
  }
  if (!r.hit) return std::nullopt;
  Vec3d local = r.ambient;
  std::string lights = "ka Ia = " + ex::vec_text(r.ambient);
  for (const LightTerm& l : r.lights) {
    local += l.diffuse + l.specular;
    const std::string name = "; light " + std::to_string(l.index);
    lights += !l.facing    ? name + " is behind the surface"
              : !l.visible ? name + " is hidden (shadow)"
                           : name + " counts (diffuse " + ex::vec_text(l.diffuse) + ", specular " +
                                 ex::vec_text(l.specular) + ")";
  }
  if (!ex::close_vectors(s.local, local))
    return which + " at object " + std::to_string(s.object) + ", point " + ex::vec_text(s.point) +
           ": illuminate gives " + ex::vec_text(s.local) + ", the rule gives " + ex::vec_text(local) + ": " + lights;
  const RayNode* r_mirror = reference_child(r, RayKind::reflect);
  const RayNode* r_refracted = reference_child(r, RayKind::refract);
  const bool r_total_internal = r.transmit && r.transmit->total_internal_reflection;
  if (r.transmit && r_total_internal != s.total_internal)
    return which + " at object " + std::to_string(s.object) + ": refract " +
           (s.total_internal ? "reports total internal reflection, the rule refracts"
                             : "refracts, the rule gives total internal reflection");
  for (const auto& child : s.children) {
    const Node& c = nodes[child.index];
    const RayNode* rc = c.kind == RayKind::reflect ? r_mirror : r_refracted;
    if (!rc) continue;
    const char* function = c.kind == RayKind::reflect ? "reflect" : "refract";
    if (!ex::close_vectors(c.ray.direction, rc->ray.direction))
      return which + " at object " + std::to_string(s.object) + ": " + function + " gives " +
             ex::vec_text(c.ray.direction) + ", the rule gives " + ex::vec_text(rc->ray.direction);
    const std::string name = std::string(c.kind == RayKind::reflect ? "its mirror ray" : "its refracted ray") +
                             " (depth " + std::to_string(c.depth) + ")";
    if (auto below = departure(*rc, nodes, child.index, name)) return below;
  }
  return std::nullopt;
}

StudentRay RaytraceStudent::tree(const std::vector<Node>& nodes, std::size_t k) const {
  const Node& n = nodes[k];
  StudentRay ray{n.kind,  n.depth,          n.ray, n.hit,  n.object, n.hit ? n.t : 0, n.point, n.normal,
                 n.local, n.total_internal, {},    n.color};
  for (const auto& child : n.children)
    ray.secondaries.push_back(StudentSecondary{child.weight, tree(nodes, child.index)});
  return ray;
}

std::vector<RaySegment> student_ray_segments(const StudentRay& root, double miss_length) {
  std::vector<RaySegment> segments;
  const auto add = [&segments, miss_length](const StudentRay& r, const auto& self) -> void {
    const RaySegment::Kind kind = r.kind == RayKind::eye       ? RaySegment::Kind::eye
                                  : r.kind == RayKind::reflect ? RaySegment::Kind::reflect
                                                               : RaySegment::Kind::refract;
    segments.push_back(
        {kind, r.ray.origin, r.hit ? r.point : r.ray.origin + normalize(r.ray.direction) * miss_length, r.hit});
    for (const auto& s : r.secondaries) self(s.ray, self);
  };
  add(root, add);
  return segments;
}

namespace {

// width × height RGB8 pixels, rows bottom-up, each painted by paint(p, i, j, k) with k = j·width + i
// (a grey checkerboard where the row is not traced yet: state 0).
template <typename Paint>
std::vector<std::uint8_t> paint_image(int width, int height, const std::vector<std::uint8_t>& state, Paint&& paint) {
  std::vector<std::uint8_t> pixels(state.size() * 3);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const std::size_t k = std::size_t(j) * std::size_t(width) + std::size_t(i);
      std::uint8_t* p = &pixels[k * 3];
      if (state[k] == 0)
        p[0] = p[1] = p[2] = ((i / 8 + j / 8) % 2) ? 40 : 52;
      else
        paint(p, k);
    }
  return pixels;
}

}  // namespace

std::vector<std::uint8_t> RaytraceStudent::student_image() const {
  return paint_image(width_, height_, state_, [this](std::uint8_t* p, std::size_t k) {
    const Vec3d c = student_[k];
    p[0] = to_byte(c.x), p[1] = to_byte(c.y), p[2] = to_byte(c.z);
  });
}

std::vector<std::uint8_t> RaytraceStudent::difference_image() const {
  return paint_image(width_, height_, state_, [this](std::uint8_t* p, std::size_t k) {
    const Vec3d r = reference_[k], d = student_[k] - r;
    if (state_[k] == 1) {  // agree: the picture, dim
      p[0] = std::uint8_t(to_byte(r.x) / 4), p[1] = std::uint8_t(to_byte(r.y) / 4),
      p[2] = std::uint8_t(to_byte(r.z) / 4);
    } else if (state_[k] == 2) {
      p[0] = 255, p[1] = 40, p[2] = 40;
    } else {
      const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
      p[0] = p[1] = std::uint8_t(96 + std::lround(159 * std::min(1.0, 8 * largest)));
      p[2] = 0;
    }
  });
}

}  // namespace cglab
