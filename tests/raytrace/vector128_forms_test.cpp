// The ray tracer's 128-bit-lane forms (the browser build's WebAssembly SIMD tests, compiled here to
// SSE2: wide_box_test.h's hit_lanes_by_four, primitives4.h's SphereTestByTwo and TriangleTestByTwo)
// against the scalar tests they stand in for: the same lanes, bit for bit the same distances.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "raytrace/primitives.h"
#include "raytrace/primitives4.h"
#include "raytrace/wide_box_test.h"

namespace cglab::raytrace {
namespace {

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }
std::uint64_t bits(double d) { return std::bit_cast<std::uint64_t>(d); }

// Directions with zero, tiny and negative components as well as ordinary ones.
Vec3d random_direction(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3d d{u(rng), u(rng), u(rng)};
  for (int k = 0; k < 3; ++k) {
    const int pick = static_cast<int>(rng() % 8);
    if (pick == 0) d[k] = 0;
    if (pick == 1) d[k] = 1e-35 * u(rng);
  }
  return d;
}

TEST(Vector128Forms, BoxLanesMatchTheScalarLoopOnQuantisedAndFloatBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-4, 4);
  int entered = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    WideNode node;
    WideBoxes boxes;
    for (int k = 0; k < 3; ++k) {
      node.origin[k] = u(rng);
      node.scale[k] = std::ldexp(1.0f, static_cast<int>(rng() % 6) - 6);
      for (int lane = 0; lane < kWideLanes; ++lane) {
        std::uint8_t a = static_cast<std::uint8_t>(rng()), b = static_cast<std::uint8_t>(rng());
        if (lane == 7) a = 255, b = 0;  // an empty lane's inverted box
        node.lo[k][lane] = std::min(a, b);
        node.hi[k][lane] = lane == 7 ? 0 : std::max(a, b);
        boxes.lo[k][lane] = node.origin[k] + node.lo[k][lane] * node.scale[k];
        boxes.hi[k][lane] = node.origin[k] + node.hi[k][lane] * node.scale[k];
      }
    }
    node.valid = static_cast<std::uint8_t>(rng());
    Ray ray{{u(rng), u(rng), u(rng)}, random_direction(rng)};
    if (trial % 2 == 0) {  // aimed at lane 0's box
      const Vec3d centre{(boxes.lo[0][0] + boxes.hi[0][0]) / 2.0, (boxes.lo[1][0] + boxes.hi[1][0]) / 2.0,
                         (boxes.lo[2][0] + boxes.hi[2][0]) / 2.0};
      ray.direction = centre - ray.origin;
    }
    const FloatRay fray(ray);
    const float t_max = trial % 5 == 0 ? 3e38f : std::abs(u(rng)) * 4;
    float scalar_near[kWideLanes], four_near[kWideLanes];
    const unsigned q_scalar = hit_lanes_scalar(node, fray, t_max, scalar_near);
    const unsigned q_four = hit_lanes_by_four(node, fray, t_max, four_near);
    ASSERT_EQ(q_scalar, q_four) << "quantised boxes, trial " << trial;
    for (int lane = 0; lane < kWideLanes; ++lane) ASSERT_EQ(bits(scalar_near[lane]), bits(four_near[lane])) << trial;
    const unsigned f_scalar = hit_lanes_scalar(boxes, node, fray, t_max, scalar_near);
    const unsigned f_four = hit_lanes_by_four(boxes, node, fray, t_max, four_near);
    ASSERT_EQ(f_scalar, f_four) << "float boxes, trial " << trial;
    for (int lane = 0; lane < kWideLanes; ++lane) ASSERT_EQ(bits(scalar_near[lane]), bits(four_near[lane])) << trial;
    entered += std::popcount(q_scalar) + std::popcount(f_scalar);
  }
  EXPECT_GT(entered, 20000);  // the rays do enter boxes: not a test of misses alone
}

// Each lane's result against the scalar test on that lane's primitive.
TEST(Vector128Forms, SphereRootsMatchIntersectSphere) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3), radius(0.05, 2);
  int hits = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    double data[16];  // four spheres: centre, radius
    for (int s = 0; s < 4; ++s) {
      for (int k = 0; k < 3; ++k) data[4 * s + k] = u(rng);
      data[4 * s + 3] = radius(rng);
    }
    Ray ray{{u(rng), u(rng), u(rng)}, random_direction(rng)};
    if (trial % 2 == 1) ray.direction = Vec3d{data[0], data[1], data[2]} + random_direction(rng) * 0.3 - ray.origin;
    if (trial % 7 == 0) {  // the origin on sphere 1, the ray tangent or through it
      const Vec3d c{data[4], data[5], data[6]};
      ray.origin = c + Vec3d(data[7], 0, 0);
      if (trial % 14 == 0) ray.direction = {0, 1, 0};
    }
    if (trial % 11 == 0) ray.direction = {0, 0, 0};  // a = 0: NaN roots, never a hit
    const double t_min = trial % 3 == 0 ? 0.0 : 1e-9, t_max = trial % 4 == 0 ? 1e30 : std::abs(u(rng)) * 2;
    const unsigned lanes = (1u << (1 + trial % 4)) - 1;
    const SphereTestByTwo test(ray, t_min);
    double t[4];
    const unsigned found = test.roots(data, lanes, t_max, t);
    for (unsigned k = 0; k < 4; ++k) {
      double expected_t = 0;
      const bool expected = ((lanes >> k) & 1) && intersect_sphere({data[4 * k], data[4 * k + 1], data[4 * k + 2]},
                                                                   data[4 * k + 3], ray, t_min, t_max, &expected_t);
      ASSERT_EQ(expected, ((found >> k) & 1) != 0) << "trial " << trial << " lane " << k;
      if (expected) {
        ASSERT_EQ(bits(expected_t), bits(t[k])) << "trial " << trial << " lane " << k;
      }
      hits += expected;
    }
  }
  EXPECT_GT(hits, 8000);
}

TEST(Vector128Forms, TriangleHitsMatchIntersectTriangle) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2, 2);
  constexpr std::size_t kStride = 4;
  int hits = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<double> lanes_data(9 * kStride);  // v0, e1, e2 by coordinate, four triangles
    Vec3d v0[4], e1[4], e2[4];
    for (std::size_t i = 0; i < 4; ++i) {
      for (int k = 0; k < 3; ++k) v0[i][k] = u(rng), e1[i][k] = u(rng), e2[i][k] = u(rng);
      if (trial % 9 == 0 && i == 2) e2[i] = e1[i] * 2.0;  // degenerate: det = 0
      for (std::size_t k = 0; k < 3; ++k) {
        lanes_data[k * kStride + i] = v0[i][k];
        lanes_data[(3 + k) * kStride + i] = e1[i][k];
        lanes_data[(6 + k) * kStride + i] = e2[i][k];
      }
    }
    Ray ray{{u(rng) * 2, u(rng) * 2, u(rng) * 2}, random_direction(rng)};
    if (trial % 5 == 0) ray.direction = (v0[0] + e1[0] * 0.25 + e2[0] * 0.25) - ray.origin;  // aimed at triangle 0
    if (trial % 13 == 0) ray.direction = v0[1] - ray.origin;                                 // through a vertex
    const double t_min = 1e-9, t_max = trial % 4 == 0 ? std::numeric_limits<double>::infinity() : std::abs(u(rng)) * 3;
    const unsigned lanes = (1u << (1 + trial % 4)) - 1;
    const TriangleTestByTwo test(ray, t_min);
    double t[4], tu[4], tv[4];
    const unsigned found = test.hits(lanes_data.data(), kStride, lanes, t_max, t, tu, tv);
    for (unsigned k = 0; k < 4; ++k) {
      double et = 0, eu = 0, ev = 0;
      const bool expected =
          ((lanes >> k) & 1) && intersect_triangle(v0[k], e1[k], e2[k], ray, t_min, t_max, &et, &eu, &ev);
      ASSERT_EQ(expected, ((found >> k) & 1) != 0) << "trial " << trial << " lane " << k;
      if (!expected) continue;
      ASSERT_EQ(bits(et), bits(t[k])) << "trial " << trial << " lane " << k;
      ASSERT_EQ(bits(eu), bits(tu[k])) << "trial " << trial << " lane " << k;
      ASSERT_EQ(bits(ev), bits(tv[k])) << "trial " << trial << " lane " << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 2000);
}

}  // namespace
}  // namespace cglab::raytrace
