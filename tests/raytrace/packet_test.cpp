// Ray packets (Accelerator::closest_packet and occluded_packet) against brute force, lane by lane:
// the same primitive, t and barycentrics as testing every primitive finds, and the same as the
// single-ray query, for spheres and triangles (and mixed leaves with cones and a plane), on float
// and quantised lane boxes; eye-ray packets of a camera's pixel blocks, rays that miss, ties,
// rays parallel to the axes (zero direction components), lanes that diverge, partial packets,
// and shadow-ray packets from hit points to a light.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/rng.h"
#include "raytrace/accelerator.h"
#include "raytrace/camera.h"
#include "raytrace/primitives.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_helpers.h"
#include "raytrace/tracer.h"

using namespace cglab;
using namespace cglab::raytrace;
using cglab::raytrace::testing::dense_spheres;
using cglab::raytrace::testing::random_point;

namespace {

// A grid of unit squares in the plane z = 0, each split into two triangles along its diagonal
// (edges and vertices shared: rays through them tie), and a soup of random triangles above it.
Scene triangle_scene(std::uint64_t seed) {
  Rng rng(seed);
  Scene s;
  s.materials.push_back({});
  for (int y = -8; y < 8; ++y)
    for (int x = -8; x < 8; ++x) {
      const Vec3d a{double(x), double(y), 0}, b{x + 1.0, double(y), 0}, c{x + 1.0, y + 1.0, 0},
          d{double(x), y + 1.0, 0};
      for (const auto& corners : {std::array<Vec3d, 3>{a, b, c}, std::array<Vec3d, 3>{a, c, d}}) {
        Triangle t{};
        for (int k = 0; k < 3; ++k) t.v[static_cast<std::size_t>(k)] = corners[static_cast<std::size_t>(k)];
        t.object = ++s.object_count;
        s.triangles.push_back(t);
      }
    }
  for (int i = 0; i < 600; ++i) {
    Triangle t{};
    const Vec3d c = random_point(rng, 8) + Vec3d(0, 0, 9);
    for (auto& v : t.v) v = c + random_point(rng, 0.8);
    t.object = ++s.object_count;
    s.triangles.push_back(t);
  }
  return s;
}

// Spheres, triangles, cones and a plane, in mixed leaves.
Scene mixed_scene(std::uint64_t seed) {
  Rng rng(seed);
  Scene s = dense_spheres(seed, 300);
  for (int i = 0; i < 300; ++i) {
    const Vec3d c = random_point(rng, 10);
    if (i % 2) {
      Triangle t{};
      for (auto& v : t.v) v = c + random_point(rng, 1.0);
      t.object = ++s.object_count;
      s.triangles.push_back(t);
    } else {
      s.cones.push_back(
          {c, rng.uniform(0.05, 0.5), c + random_point(rng, 1.5), rng.uniform(0.0, 0.5), ++s.object_count, 0});
    }
  }
  s.planes.push_back({{0, 1, 0}, -11, ++s.object_count, 0});
  return s;
}

// The distance at which the primitive of `hit` alone meets the ray in (t_min, t_max), tested on
// the scene's own sphere or triangle (each primitive of these scenes is an object of its own).
double primitive_distance(const Scene& scene, const Accelerator& accel, const Hit& hit, const Ray& ray, double t_min,
                          double t_max) {
  const std::uint32_t object = accel.owner(hit).object;
  double t = NAN, u, v;
  for (const Sphere& s : scene.spheres)
    if (s.object == object && !intersect_sphere(s.center, s.radius, ray, t_min, t_max, &t)) t = NAN;
  for (const Triangle& tr : scene.triangles)
    if (tr.object == object &&
        !intersect_triangle(tr.v[0], tr.v[1] - tr.v[0], tr.v[2] - tr.v[0], ray, t_min, t_max, &t, &u, &v))
      t = NAN;
  return t;
}

// Every lane of a packet of `rays` (any count: packets of eight and a partial one) as brute force
// and the single-ray queries answer it, closest hits and occlusion. Where two primitives meet the
// ray at the very same t, which one a query keeps depends on the order it tests them in (brute
// force and the single ray differ there too): a lane's primitive may then differ from the single
// ray's if `ties` allows it and it meets the ray at that same t, checked here on the scene's own
// primitive. Returns the number of such lanes.
int expect_packet_as_brute_force(const Accelerator& accel, const std::vector<Ray>& rays, double t_min, double t_max,
                                 const std::string& what, const Scene* ties = nullptr) {
  std::vector<Hit> hits(rays.size());
  accel.closest_packet(rays.data(), static_cast<int>(rays.size()), t_min, t_max, hits.data());
  std::vector<char> blocked(rays.size());
  auto* blocked_lanes = reinterpret_cast<bool*>(blocked.data());
  accel.occluded_packet(rays.data(), static_cast<int>(rays.size()), t_min, t_max, blocked_lanes);
  int tied = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const std::string lane = what + ", lane " + std::to_string(k);
    const Hit reference = accel.closest_brute_force(rays[k], t_min, t_max);
    const Hit single = accel.closest(rays[k], t_min, t_max);
    EXPECT_EQ(blocked_lanes[k], reference.found()) << lane;
    EXPECT_EQ(hits[k].found(), reference.found()) << lane;
    if (!reference.found() || !hits[k].found()) continue;
    EXPECT_EQ(hits[k].t, reference.t) << lane;
    if (hits[k].primitive == single.primitive) {
      EXPECT_EQ(hits[k].u, single.u) << lane;
      EXPECT_EQ(hits[k].v, single.v) << lane;
      continue;
    }
    ++tied;
    EXPECT_TRUE(ties) << lane << ": another primitive than the single ray's";
    if (ties) {
      EXPECT_EQ(primitive_distance(*ties, accel, hits[k], rays[k], t_min, t_max), reference.t) << lane;
    }
  }
  return tied;
}

// The eye rays of the camera's pixel blocks of bw × bh (a tile's packets), in rows of blocks;
// the last block of a row or column is partial where the image is not a multiple.
int expect_eye_packets_as_brute_force(const Accelerator& accel, const Camera& camera, int bw, int bh,
                                      const std::string& what, const Scene* ties = nullptr) {
  int tied = 0;
  const RayCamera eye(camera);
  for (int y0 = 0; y0 < camera.height; y0 += bh)
    for (int x0 = 0; x0 < camera.width; x0 += bw) {
      std::vector<Ray> rays;
      for (int j = y0; j < std::min(camera.height, y0 + bh); ++j)
        for (int i = x0; i < std::min(camera.width, x0 + bw); ++i) rays.push_back(eye.ray(i, j));
      tied += expect_packet_as_brute_force(accel, rays, 0, INFINITY,
                                           what + " block " + std::to_string(x0) + "," + std::to_string(y0), ties);
    }
  return tied;
}

Camera view(const Vec3d& eye, const Vec3d& center, int w, int h, double half) {
  Camera c;
  c.width = w, c.height = h;
  c.left = c.bottom = -half;
  c.right = c.top = half;
  c.near = 1;
  c.eye = eye;
  c.center = center;
  c.up = {0, 1, 0};
  return c;
}

// Shadow rays as the tracer casts them, from each eye ray's hit toward `light` (t in (0, 1)).
std::vector<Ray> shadow_rays(const Accelerator& accel, const std::vector<Ray>& eye_rays, const Vec3d& light) {
  std::vector<Ray> rays;
  for (const Ray& ray : eye_rays) {
    const Hit hit = accel.closest(ray);
    if (!hit.found()) continue;
    const SurfacePoint sp = accel.surface(ray, hit);
    const Vec3d origin = offset_point(sp.position, sp.geometric_normal);
    rays.push_back({origin, light - origin});
  }
  return rays;
}

}  // namespace

// Eye-ray packets of 4×2 and 8×1 pixel blocks over a 36×22 image (partial blocks at its right
// and top edges), into dense clouds of 10³ and 3·10⁴ spheres, the view reaching past the cloud
// (rays that miss), on the float lane boxes and on the quantised ones; and the same packets'
// shadow rays to two lights.
TEST(RaytracePackets, EyeAndShadowPacketsOnSpheresEqualBruteForce) {
  for (const auto& [count, float_boxes] : {std::pair{1000, true}, {30000, true}, {1000, false}, {30000, false}}) {
    BvhBuildOptions options;
    if (!float_boxes) options.float_boxes_up_to = 0;
    const Scene scene = dense_spheres(static_cast<std::uint64_t>(count), count);
    const Accelerator accel(scene, options);
    const std::string what = std::to_string(count) + (float_boxes ? " float" : " quantised");
    const Camera camera = view({3, 2, 25}, {0, 0, 0}, 36, 22, 0.55);
    expect_eye_packets_as_brute_force(accel, camera, 4, 2, what + " 4x2");
    expect_eye_packets_as_brute_force(accel, camera, 8, 1, what + " 8x1");
    const RayCamera eye(camera);
    std::vector<Ray> eye_rays;
    for (int j = 0; j < camera.height; ++j)
      for (int i = 0; i < camera.width; ++i) eye_rays.push_back(eye.ray(i, j));
    for (const Vec3d& light : {Vec3d(8, 12, 25), Vec3d(0, 0, 12)}) {
      const std::vector<Ray> shadows = shadow_rays(accel, eye_rays, light);
      EXPECT_GT(shadows.size(), eye_rays.size() / 2) << what;
      for (std::size_t first = 0; first < shadows.size(); first += 8) {
        const std::vector<Ray> packet(shadows.begin() + static_cast<long>(first),
                                      shadows.begin() + static_cast<long>(std::min(shadows.size(), first + 8)));
        expect_packet_as_brute_force(accel, packet, 0, 1, what + " shadow " + std::to_string(first));
      }
    }
  }
}

// Packets whose lanes diverge: random origins and directions (signs differ between lanes: the
// packet goes ray by ray), the same sign but spread over a wide cone, a packet where one lane is
// far from the rest, partial packets of 1 to 7 rays, and t windows around the hits.
TEST(RaytracePackets, DivergentAndPartialPacketsEqualBruteForce) {
  const Scene scene = dense_spheres(7, 5000);
  const Accelerator accel(scene);
  Rng rng(11);
  for (int p = 0; p < 60; ++p) {
    std::vector<Ray> random_rays, same_sign;
    for (int k = 0; k < 8; ++k) {
      const Vec3d origin = random_point(rng, 14);
      random_rays.push_back({origin, random_point(rng, 10) - origin});
      const Vec3d d = random_point(rng, 1);
      same_sign.push_back({Vec3d(-15, -15, -15) + random_point(rng, 1),
                           {std::abs(d.x) + 0.1, std::abs(d.y) + 0.1, std::abs(d.z) + 0.1}});
    }
    expect_packet_as_brute_force(accel, random_rays, 0, INFINITY, "random " + std::to_string(p));
    expect_packet_as_brute_force(accel, same_sign, 0, INFINITY, "wide cone " + std::to_string(p));
    std::vector<Ray> one_far = same_sign;
    for (Ray& r : one_far) r.direction = same_sign[0].direction + random_point(rng, 0.01);
    one_far[5].origin = {-30, -2, -1};
    expect_packet_as_brute_force(accel, one_far, 0, INFINITY, "one lane apart " + std::to_string(p));
    const int count = 1 + p % 7;
    expect_packet_as_brute_force(accel, std::vector<Ray>(same_sign.begin(), same_sign.begin() + count), 0, INFINITY,
                                 "partial " + std::to_string(count));
    const Hit first = accel.closest_brute_force(same_sign[0]);
    if (first.found())
      for (const auto& [lo, hi] : {std::pair{0.0, first.t * 0.999}, std::pair{first.t * 0.999, first.t * 1.001},
                                   std::pair{first.t, double{INFINITY}}})
        expect_packet_as_brute_force(accel, same_sign, lo, hi, "window " + std::to_string(p));
  }
}

// Rays parallel to the axes (two or all but one direction components zero, of either sign of
// zero), into the cloud and along the grid of a triangle scene's shared edges and vertices
// (ties between the two triangles of a square and between squares), and packets that hit
// nothing.
TEST(RaytracePackets, AxisParallelRaysTiesAndMissesEqualBruteForce) {
  const Scene spheres = dense_spheres(3, 3000), triangles = triangle_scene(5);
  const Accelerator sphere_accel(spheres), triangle_accel(triangles);
  Rng rng(13);
  int tied = 0;
  for (int p = 0; p < 40; ++p) {
    for (const Vec3d& d : {Vec3d(0, 0, -1), Vec3d(-0.0, 0, 1), Vec3d(1, 0, -0.0), Vec3d(0, -1, 0), Vec3d(0, 0.3, -1)}) {
      std::vector<Ray> rays;
      const Vec3d base = random_point(rng, 9) - d * 15.0;
      for (int k = 0; k < 8; ++k) rays.push_back({base + Vec3d(0.05 * (k % 4), 0.05 * (k / 4), 0.03 * k), d});
      expect_packet_as_brute_force(sphere_accel, rays, 0, INFINITY, "axis-parallel into spheres " + std::to_string(p));
    }
    // Down onto the grid: through vertices, along edges and diagonals (ties), from one point.
    std::vector<Ray> grid;
    const Vec3d eye{rng.uniform(-3, 3), rng.uniform(-3, 3), 20};
    const double x0 = std::floor(rng.uniform(-6, 5)), y0 = std::floor(rng.uniform(-6, 5));
    for (int k = 0; k < 8; ++k) {
      const Vec3d target{x0 + 0.5 * (k % 4), y0 + 0.5 * (k / 4), 0};
      grid.push_back({eye, target - eye});
    }
    tied += expect_packet_as_brute_force(triangle_accel, grid, 0, INFINITY, "grid vertices " + std::to_string(p),
                                         &triangles);
    std::vector<Ray> straight_down;
    for (int k = 0; k < 8; ++k) straight_down.push_back({{x0 + 0.5 * (k % 4), y0 + 0.25 * k, 5}, {0, 0, -1}});
    tied += expect_packet_as_brute_force(triangle_accel, straight_down, 0, INFINITY,
                                         "straight down " + std::to_string(p), &triangles);
    std::vector<Ray> away;
    for (int k = 0; k < 8; ++k) away.push_back({{x0 + 0.1 * k, y0, 30}, {0.01 * k, 0.02, 1}});
    expect_packet_as_brute_force(triangle_accel, away, 0, INFINITY, "missing " + std::to_string(p));
  }
  // Coincident spheres: every ray ties between two copies.
  Scene twins;
  twins.materials.push_back({});
  for (int i = 0; i < 50; ++i)
    for (int copy = 0; copy < 2; ++copy)
      twins.spheres.push_back({Vec3d(i % 10, i / 10, 0), 0.4, ++twins.object_count, 0});
  const Accelerator twin_accel(twins);
  const Camera camera = view({4.5, 2, 15}, {4.5, 2, 0}, 20, 12, 0.5);
  tied += expect_eye_packets_as_brute_force(twin_accel, camera, 4, 2, "twins", &twins);
  std::printf("lanes at a tie whose primitive differs from the single ray's: %d\n", tied);
}

// Triangle soups and mixed leaves (spheres, triangles, cones, a plane) through camera blocks.
TEST(RaytracePackets, TrianglesAndMixedLeavesEqualBruteForce) {
  for (const auto& [float_boxes, seed] : {std::pair{true, 1}, {false, 2}}) {
    BvhBuildOptions options;
    if (!float_boxes) options.float_boxes_up_to = 0;
    const Scene triangles = triangle_scene(static_cast<std::uint64_t>(seed));
    const Accelerator triangle_accel(triangles, options);
    expect_eye_packets_as_brute_force(triangle_accel, view({2, -14, 16}, {0, 0, 3}, 30, 20, 0.5), 4, 2, "triangles");
    const Scene mixed = mixed_scene(static_cast<std::uint64_t>(seed));
    const Accelerator mixed_accel(mixed, options);
    expect_eye_packets_as_brute_force(mixed_accel, view({1, 3, 24}, {0, 0, 0}, 30, 20, 0.5), 4, 2, "mixed");
  }
}

// The render's packet path (renderer.cpp's pass 0 through Tracer::trace_eye_packet: eye and
// shadow packets, secondary rays one by one) against tracing each pixel's eye ray alone: the same
// colors and ids bit for bit, on a scene large enough for packets with two lights, a plane, and
// mirror and glass materials, at a size whose tiles end in partial packets.
TEST(RaytracePackets, RenderedPacketsEqualRayByRayTracing) {
  Scene scene = mixed_scene(4);
  scene.materials = {{}, {}, {}};
  scene.materials[0].ka = {0.1, 0.2, 0.3}, scene.materials[0].kd = {0.6, 0.5, 0.4}, scene.materials[0].ks = Vec3d(0.3);
  scene.materials[1].kd = Vec3d(0.2), scene.materials[1].reflect = 0.5;
  scene.materials[2].transmit = 0.7, scene.materials[2].ior = 1.5, scene.materials[2].ks = Vec3d(0.5);
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) scene.spheres[i].material = static_cast<std::uint32_t>(i % 3);
  scene.lights = {{{8, 12, 25}, Vec3d(0.7)}, {{-6, 3, 14}, Vec3d(0.4)}};
  scene.ambient = Vec3d(0.2);
  scene.camera = view({1, 3, 24}, {0, 0, 0}, 37, 23, 0.5);
  const Accelerator accel(scene);
  ASSERT_TRUE(accel.packets_pay());
  RenderOptions options;
  options.threads = 1;
  const RenderResult result = render(scene, accel, options);
  const Tracer tracer(scene, accel);
  const RayCamera camera(scene.camera);
  int lit = 0;
  for (int j = 0; j < scene.camera.height; ++j)
    for (int i = 0; i < scene.camera.width; ++i) {
      RayStats stats;
      PrimaryInfo info;
      info.geometry = false;
      const Vec3d expected = tracer.trace_eye(camera.ray(i, j), stats, &info);
      const Vec3d got = result.frame.color(i, j);
      ASSERT_EQ(got.x, expected.x) << i << "," << j;
      ASSERT_EQ(got.y, expected.y) << i << "," << j;
      ASSERT_EQ(got.z, expected.z) << i << "," << j;
      ASSERT_EQ(result.frame.ids[result.frame.index(i, j)], info.object) << i << "," << j;
      lit += stats.shadow_rays > 0;
    }
  EXPECT_GT(lit, scene.camera.width * scene.camera.height / 3);
}
