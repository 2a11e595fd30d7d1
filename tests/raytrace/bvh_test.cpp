// The BVH against brute force: on random scenes of spheres, triangles and cones (and a plane),
// closest hits must be identical — same primitive, same t — and shadow queries must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/rng.h"
#include "raytrace/accelerator.h"
#include "raytrace/polygon_triangulation.h"
#include "raytrace/scene_helpers.h"

using namespace cglab;
using namespace cglab::raytrace;
using cglab::raytrace::testing::dense_spheres;
using cglab::raytrace::testing::random_point;

namespace {

Scene random_scene(std::uint64_t seed, int count) {
  Rng rng(seed);
  Scene s;
  s.materials.push_back({});
  for (int i = 0; i < count; ++i) {
    const int kind = static_cast<int>(rng.integer(0, 2));
    const Vec3d c = random_point(rng, 10);
    const std::uint32_t id = ++s.object_count;
    if (kind == 0) {
      s.spheres.push_back({c, rng.uniform(0.05, 1.0), id, 0});
    } else if (kind == 1) {
      Triangle t{};
      for (auto& v : t.v) v = c + random_point(rng, 1.0);
      t.object = id;
      s.triangles.push_back(t);
    } else {
      s.cones.push_back({c, rng.uniform(0.05, 0.5), c + random_point(rng, 1.5), rng.uniform(0.0, 0.5), id, 0});
    }
  }
  s.planes.push_back({{0, 1, 0}, -12, ++s.object_count, 0});
  return s;
}

}  // namespace

TEST(RaytraceBvh, ClosestHitsEqualBruteForce) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scene scene = random_scene(seed, 600);
    const Accelerator accel(scene);
    ASSERT_LE(accel.bvh().depth, 64);
    Rng rng(seed + 100);
    int hits = 0;
    for (int k = 0; k < 3000; ++k) {
      const Ray ray{random_point(rng, 14), random_point(rng, 1)};
      const Hit a = accel.closest(ray), b = accel.closest_brute_force(ray);
      ASSERT_EQ(a.primitive, b.primitive) << "seed " << seed << " ray " << k;
      if (a.found()) {
        ++hits;
        EXPECT_EQ(a.t, b.t);
        // Shadow query up to just before the closest hit is free; just past it is blocked.
        EXPECT_FALSE(accel.occluded(ray, 0, a.t * (1 - 1e-9)));
        EXPECT_TRUE(accel.occluded(ray, 0, a.t * (1 + 1e-9)));
      } else {
        EXPECT_FALSE(accel.occluded(ray, 0, INFINITY));
      }
    }
    EXPECT_GT(hits, 500);  // the test exercises hits, not only misses
  }
}

// Rays that graze: tangent to spheres (just inside and just outside the silhouette) and through
// the corners and edges of BVH boxes, on a scene whose leaves are partly of one kind (traversed
// without the slot indirection) and partly mixed (clusters of all three kinds, larger leaves).
TEST(RaytraceBvh, GrazingRaysAndMixedLeavesEqualBruteForce) {
  for (std::uint64_t seed : {11u, 12u}) {
    Scene scene = random_scene(seed, 400);
    Rng rng(seed + 7);
    for (int cluster = 0; cluster < 40; ++cluster) {  // tight clusters: mixed leaves
      const Vec3d c = random_point(rng, 9);
      scene.spheres.push_back({c + random_point(rng, 0.2), rng.uniform(0.05, 0.3), ++scene.object_count, 0});
      Triangle t{};
      for (auto& v : t.v) v = c + random_point(rng, 0.3);
      t.object = ++scene.object_count;
      scene.triangles.push_back(t);
      scene.cones.push_back(
          {c + random_point(rng, 0.2), 0.1, c + random_point(rng, 0.4), 0.05, ++scene.object_count, 0});
    }
    for (const double traversal_cost : {1.0, 4.0}) {
      const Accelerator accel(scene, {16, 8, traversal_cost});
      std::vector<Ray> rays;
      for (const Sphere& s : scene.spheres) {
        const Vec3d origin = random_point(rng, 14);
        const Vec3d to = s.center - origin;
        Vec3d side = cross(to, random_point(rng, 1));
        side = side / length(side);
        for (const double f : {1 - 1e-12, 1 - 1e-7, 1 + 1e-12, 1 + 1e-7})
          rays.push_back({origin, s.center + side * (s.radius * f) - origin});
      }
      const Bvh& bvh = accel.bvh();
      for (std::size_t n = 0; n < bvh.nodes.size(); n += 3) {
        if (n == 1) continue;  // padding
        const BvhNode& b = bvh.nodes[n];
        const Vec3d corner{rng.integer(0, 1) ? b.lo[0] : b.hi[0], rng.integer(0, 1) ? b.lo[1] : b.hi[1],
                           rng.integer(0, 1) ? b.lo[2] : b.hi[2]};
        const Vec3d edge{b.lo[0] + (b.hi[0] - b.lo[0]) * rng.uniform(0, 1), corner.y, corner.z};
        const Vec3d origin = random_point(rng, 14);
        rays.push_back({origin, corner - origin});
        rays.push_back({origin, edge - origin});
        // Axis-parallel through the corner (a zero direction component).
        rays.push_back({Vec3d{corner.x, corner.y, 13.0}, Vec3d{0, 0, -1}});
      }
      int hits = 0;
      for (std::size_t k = 0; k < rays.size(); ++k) {
        const Ray& ray = rays[k];
        const Hit a = accel.closest(ray), b = accel.closest_brute_force(ray);
        ASSERT_EQ(a.primitive, b.primitive) << "seed " << seed << " ray " << k;
        if (!a.found()) {
          EXPECT_FALSE(accel.occluded(ray, 0, INFINITY));
          continue;
        }
        ++hits;
        EXPECT_EQ(a.t, b.t);
        EXPECT_EQ(a.u, b.u);
        EXPECT_EQ(a.v, b.v);
        EXPECT_FALSE(accel.occluded(ray, 0, a.t * (1 - 1e-9)));
        EXPECT_TRUE(accel.occluded(ray, 0, a.t * (1 + 1e-9)));
      }
      EXPECT_GT(hits, 300);
    }
  }
}

TEST(RaytraceBvh, EveryPrimitiveInExactlyOneLeafAndLeavesBounded) {
  std::vector<Box> boxes;
  Rng rng(7);
  for (int i = 0; i < 5000; ++i) {
    const Vec3d c = random_point(rng, 100);
    boxes.push_back({c - Vec3d(0.5), c + Vec3d(0.5)});
  }
  for (int i = 0; i < 100; ++i) boxes.push_back({Vec3d(3.0), Vec3d(3.0)});  // coincident centroids
  const Bvh bvh = build_bvh(boxes);
  std::vector<int> seen(boxes.size(), 0);
  for (std::size_t n = 0; n < bvh.nodes.size(); ++n) {
    const BvhNode& node = bvh.nodes[n];
    if (n == 1 || node.count == 0) continue;  // slot 1 is padding
    EXPECT_LE(node.count, 8u);
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const Box& b = boxes[bvh.order[i]];
      ++seen[bvh.order[i]];
      for (int k = 0; k < 3; ++k) {  // the leaf box contains its primitives
        EXPECT_LE(node.lo[k], b.lo[static_cast<std::size_t>(k)]);
        EXPECT_GE(node.hi[k], b.hi[static_cast<std::size_t>(k)]);
      }
    }
  }
  for (int s : seen) ASSERT_EQ(s, 1);
}

TEST(RaytraceTriangulation, ConcavePolygonCoveredExactly) {
  // A comb (concave, 12 vertices) in the plane z = 2, counter-clockwise about +z.
  const std::vector<Vec2d> outline = {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1},
                                      {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  std::vector<Vec3d> v;
  for (const auto& p : outline) v.push_back({p.x, p.y, 2});
  double shoelace = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) shoelace += cross(outline[i], outline[(i + 1) % outline.size()]);
  shoelace /= 2;
  ASSERT_DOUBLE_EQ(shoelace, 5 * 1 + 3 * 2);  // base strip + three teeth of 1×2

  auto inside = [&](const Vec2d& q) {  // even-odd rule, independent of the clipper
    bool in = false;
    for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
      const Vec2d a = outline[i], b = outline[j];
      if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
  };
  const auto tris = triangulate_polygon(v);
  EXPECT_EQ(tris.size(), outline.size() - 2);
  double area = 0;
  for (const auto& t : tris) {
    const Vec3d n = cross(v[static_cast<std::size_t>(t[1])] - v[static_cast<std::size_t>(t[0])],
                          v[static_cast<std::size_t>(t[2])] - v[static_cast<std::size_t>(t[0])]);
    EXPECT_GT(n.z, 0);  // wound like the polygon
    area += n.z / 2;
    const Vec3d c =
        (v[static_cast<std::size_t>(t[0])] + v[static_cast<std::size_t>(t[1])] + v[static_cast<std::size_t>(t[2])]) /
        3.0;
    EXPECT_TRUE(inside({c.x, c.y})) << c.x << "," << c.y;
  }
  EXPECT_NEAR(area, shoelace, 1e-12);
}

TEST(RaytraceTriangulation, ClockwiseTiltedAndDegenerateInputs) {
  // Clockwise about +z in a tilted plane: still covered, wound clockwise like its input.
  const std::vector<Vec3d> square = {{0, 0, 0}, {0, 1, 1}, {1, 1, 1}, {1, 0, 0}};
  const auto tris = triangulate_polygon(square);
  ASSERT_EQ(tris.size(), 2u);
  const Vec3d polygon_normal = newell_normal(square);
  for (const auto& t : tris)
    EXPECT_GT(dot(cross(square[static_cast<std::size_t>(t[1])] - square[static_cast<std::size_t>(t[0])],
                        square[static_cast<std::size_t>(t[2])] - square[static_cast<std::size_t>(t[0])]),
                  polygon_normal),
              0);
  EXPECT_TRUE(triangulate_polygon(std::vector<Vec3d>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).empty());
  // Repeated and collinear vertices.
  const auto t2 =
      triangulate_polygon(std::vector<Vec3d>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  double area = 0;
  const std::vector<Vec3d> pts = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  for (const auto& t : t2)
    area += cross(pts[static_cast<std::size_t>(t[1])] - pts[static_cast<std::size_t>(t[0])],
                  pts[static_cast<std::size_t>(t[2])] - pts[static_cast<std::size_t>(t[0])])
                .z /
            2;
  EXPECT_NEAR(area, 4, 1e-12);
}

namespace {

// What any ray query must answer, by testing every primitive.
void expect_same_as_brute_force(const Accelerator& accel, const Ray& ray, double t_min, double t_max,
                                const std::string& what) {
  const Hit a = accel.closest(ray, t_min, t_max), b = accel.closest_brute_force(ray, t_min, t_max);
  ASSERT_EQ(a.primitive, b.primitive) << what;
  if (a.found()) {
    EXPECT_EQ(a.t, b.t) << what;
    EXPECT_EQ(a.u, b.u) << what;  // a triangle's barycentrics (0 for other kinds)
    EXPECT_EQ(a.v, b.v) << what;
    EXPECT_GT(a.t, t_min) << what;
    EXPECT_LT(a.t, t_max) << what;
  }
  EXPECT_EQ(accel.occluded(ray, t_min, t_max), b.found()) << what;
}

}  // namespace

// The wide traversal, on float lane boxes and on the quantised ones, against brute force on dense
// sphere clouds (10³ to 3·10⁴ spheres): random rays, rays starting inside spheres, rays grazing
// silhouettes from inside and outside, and t_min/t_max windows that cut the ray before, inside and
// after its first hits.
TEST(RaytraceBvh, DenseSpheresEqualBruteForceWithEdgeCases) {
  for (const auto& [count, float_boxes] : {std::pair{1000, true}, {30000, true}, {1000, false}, {30000, false}}) {
    BvhBuildOptions options;
    if (!float_boxes) options.float_boxes_up_to = 0;  // the quantised boxes only
    const Scene scene = dense_spheres(static_cast<std::uint64_t>(count), count);
    const Accelerator accel(scene, options);
    Rng rng(static_cast<std::uint64_t>(count) + 5);
    int hits = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec3d origin = random_point(rng, 14);
      const Ray ray{origin, random_point(rng, 10) - origin};  // toward the cloud: most rays hit
      expect_same_as_brute_force(accel, ray, 0, INFINITY, "random ray " + std::to_string(k));
      hits += accel.closest(ray).found();
      // A window around the first hit's distance: before it, across it, and past it.
      const Hit first = accel.closest_brute_force(ray);
      if (first.found()) {
        for (const auto& [lo, hi] : {std::pair{0.0, first.t * 0.999}, std::pair{first.t * 0.999, first.t * 1.001},
                                     std::pair{first.t * 1.001, first.t * 3}, std::pair{first.t, double{INFINITY}}})
          expect_same_as_brute_force(accel, ray, lo, hi, "window ray " + std::to_string(k));
      }
    }
    EXPECT_GT(hits, 200);
    for (int k = 0; k < 300; ++k) {
      const Sphere& s = scene.spheres[static_cast<std::size_t>(rng.integer(0, count - 1))];
      // From inside: the nearest hit is this sphere's far side or something inside it.
      const Vec3d inside = s.center + random_point(rng, s.radius * 0.5);
      expect_same_as_brute_force(accel, {inside, random_point(rng, 1)}, 0, INFINITY, "inside ray " + std::to_string(k));
      // Grazing: tangent just inside and just outside the silhouette, from near and from afar.
      const Vec3d origin = s.center + random_point(rng, k % 2 ? 2.0 : 30.0);
      const Vec3d to = s.center - origin;
      Vec3d side = cross(to, random_point(rng, 1));
      side = side / length(side);
      for (const double f : {1 - 1e-9, 1 + 1e-9}) {
        const Ray graze{origin, s.center + side * (s.radius * f) - origin};
        expect_same_as_brute_force(accel, graze, 0, INFINITY, "grazing ray " + std::to_string(k));
        expect_same_as_brute_force(accel, graze, 0.5, 0.9, "grazing ray in a window " + std::to_string(k));
      }
    }
  }
}

// Every primitive lies inside the quantised box of its leaf lane and of every lane above it:
// the rounding to the 8-bit grids is outward everywhere (a child node's grid may reach a little
// past its parent's lane box, which is harmless: only the primitives must be inside). Likewise
// the float lane boxes (WideBvh::boxes), which must also be parallel to the nodes.
TEST(RaytraceBvh, QuantisedAndFloatWideBoxesContainTheirPrimitives) {
  std::vector<Box> boxes;
  Rng rng(23);
  for (int i = 0; i < 20000; ++i) {
    const Vec3d c = random_point(rng, 1000) * (i % 3 == 0 ? 1e-3 : 1.0);  // two scales in one tree
    const Vec3d h{rng.uniform(0, 2), rng.uniform(0, 2), i % 7 == 0 ? 0.0 : rng.uniform(0, 2)};  // some flat boxes
    boxes.push_back({c - h, c + h});
  }
  const Bvh bvh = build_bvh(boxes);
  const WideBvh wide = collapse_to_wide(bvh, true);
  ASSERT_EQ(wide.boxes.size(), wide.nodes.size());
  ASSERT_EQ(collapse_to_wide(bvh).boxes.size(), 0u);
  auto lane_box = [&](std::uint32_t index, int k, bool float_boxes) {
    const WideNode& n = wide.nodes[index];
    Box b;
    for (std::size_t a = 0; a < 3; ++a) {
      b.lo[a] = float_boxes ? wide.boxes[index].lo[a][k]
                            : static_cast<double>(n.origin[a]) + n.lo[a][k] * static_cast<double>(n.scale[a]);
      b.hi[a] = float_boxes ? wide.boxes[index].hi[a][k]
                            : static_cast<double>(n.origin[a]) + n.hi[a][k] * static_cast<double>(n.scale[a]);
    }
    return b;
  };
  auto contains = [](const Box& outer, const Box& inner) {
    for (std::size_t a = 0; a < 3; ++a)
      if (!(outer.lo[a] <= inner.lo[a] && inner.hi[a] <= outer.hi[a])) return false;
    return true;
  };
  // Depth first, carrying the intersection of the lane boxes on the way down.
  for (const bool float_boxes : {false, true}) {
    std::vector<std::pair<std::uint32_t, Box>> stack{{0u, Box{Vec3d(-INFINITY), Vec3d(INFINITY)}}};
    std::size_t primitives = 0;
    while (!stack.empty()) {
      const auto [index, above] = stack.back();
      stack.pop_back();
      const WideNode& n = wide.nodes[index];
      for (int k = 0; k < kWideLanes; ++k) {
        if (!(n.valid >> k & 1)) continue;
        const Box lane = lane_box(index, k, float_boxes);
        const Box both{max(above.lo, lane.lo), min(above.hi, lane.hi)};
        if (n.meta[k] == 0) {
          stack.push_back({n.child[k], both});
          continue;
        }
        for (std::uint32_t i = n.child[k]; i < n.child[k] + (n.meta[k] & WideNode::kCountMask); ++i, ++primitives)
          ASSERT_TRUE(contains(both, boxes[bvh.order[i]])) << "primitive slot " << i;
      }
    }
    EXPECT_EQ(primitives, boxes.size());
  }
}

// Leaves of 1 to 9 spheres (a tight cluster builds one or two leaves; with AVX2 they are tested
// four at a time, the last group masked): every sphere's hit, from outside and from inside, along
// the cluster (all spheres on the ray) and grazing each, as brute force finds it.
TEST(RaytraceBvh, SphereLeavesOfEveryLengthEqualBruteForce) {
  for (int count = 1; count <= 9; ++count) {
    Scene scene;
    scene.materials.push_back({});
    Rng rng(static_cast<std::uint64_t>(100 + count));
    for (int i = 0; i < count; ++i)
      scene.spheres.push_back(
          {Vec3d(0.3 * i, 0.05 * i, 0) + random_point(rng, 0.01), 0.2 + 0.01 * i, ++scene.object_count, 0});
    const Accelerator accel(scene);
    expect_same_as_brute_force(accel, {{-5, 0.2, 0}, {1, 0, 0}}, 0, INFINITY, "along the cluster");
    expect_same_as_brute_force(accel, {{5, 0.2, 0}, {-1, 0, 0}}, 0, INFINITY, "along, backwards");
    for (const Sphere& s : scene.spheres) {
      const std::string what = std::to_string(count) + " spheres, object " + std::to_string(s.object);
      expect_same_as_brute_force(accel, {s.center + Vec3d(0, 0, 4), {0, 0, -1}}, 0, INFINITY, what);
      expect_same_as_brute_force(accel, {s.center, {0.3, 1, 0.2}}, 0, INFINITY, what + " from its centre");
      for (const double f : {1 - 1e-9, 1 + 1e-9})
        expect_same_as_brute_force(accel, {s.center + Vec3d(s.radius * f, 0, 4), {0, 0, -1}}, 0, INFINITY,
                                   what + " grazing");
    }
  }
}

// Leaves of 1 to 9 triangles (a small stack of tilted, overlapping triangles; with AVX2 tested four
// at a time): rays through each triangle's centroid from both sides, near its edges, and through
// the whole stack, as brute force finds them (same triangle, same t).
TEST(RaytraceBvh, TriangleLeavesOfEveryLengthEqualBruteForce) {
  for (int count = 1; count <= 9; ++count) {
    Scene scene;
    scene.materials.push_back({});
    Rng rng(static_cast<std::uint64_t>(200 + count));
    for (int i = 0; i < count; ++i) {
      Triangle t{};
      const Vec3d c(0.1 * i, 0, 0.2 * i);
      for (auto& v : t.v) v = c + random_point(rng, 1.0);
      t.object = ++scene.object_count;
      scene.triangles.push_back(t);
    }
    const Accelerator accel(scene);
    expect_same_as_brute_force(accel, {{0.4, 0, -5}, {0.01, 0.02, 1}}, 0, INFINITY, "through the stack");
    for (const Triangle& t : scene.triangles) {
      const std::string what = std::to_string(count) + " triangles, object " + std::to_string(t.object);
      const Vec3d centroid = (t.v[0] + t.v[1] + t.v[2]) / 3.0;
      const Vec3d normal = cross(t.v[1] - t.v[0], t.v[2] - t.v[0]);
      expect_same_as_brute_force(accel, {centroid + normal * 3.0, normal * -1.0}, 0, INFINITY, what + " front");
      expect_same_as_brute_force(accel, {centroid - normal * 3.0, normal}, 0, INFINITY, what + " back");
      for (const double f : {0.999999, 1.000001}) {  // just inside and just outside vertex 0's corner
        const Vec3d near_corner = centroid + (t.v[0] - centroid) * f;
        expect_same_as_brute_force(accel, {near_corner + normal * 3.0, normal * -1.0}, 0, INFINITY, what + " corner");
      }
    }
  }
}
