// Each primitive's intersection against analytic answers (tests of raytrace/primitives.h).
#include <gtest/gtest.h>

#include <cmath>

#include "raytrace/primitives.h"

using namespace cglab;
using namespace cglab::raytrace;

TEST(RaytracePrimitives, SphereHitFromOutsideGivesNearRoot) {
  // Unit sphere at (0,0,-5), ray from the origin along −z with |d| = 2: surface at z = −4 → t = 2.
  double t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, -5}, 1, {{0, 0, 0}, {0, 0, -2}}, 0, INFINITY, &t));
  EXPECT_DOUBLE_EQ(t, 2.0);
}

TEST(RaytracePrimitives, SphereFromInsideGivesFarRoot) {
  double t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, 0}, 3, {{1, 0, 0}, {1, 0, 0}}, 0, INFINITY, &t));
  EXPECT_DOUBLE_EQ(t, 2.0);
}

TEST(RaytracePrimitives, SphereMissAndRange) {
  double t = 0;
  // Tangent plus a hair: the center is 2.0001 from the line, the radius 2.
  EXPECT_FALSE(intersect_sphere({0, 2.0001, -5}, 2, {{0, 0, 0}, {0, 0, -1}}, 0, INFINITY, &t));
  // Offset 1.5 from the axis with radius 1: the line passes 0.5 outside.
  EXPECT_FALSE(intersect_sphere({1.5, 0, -5}, 1, {{0, 0, 0}, {0, 0, -1}}, 0, INFINITY, &t));
  // Behind the ray.
  EXPECT_FALSE(intersect_sphere({0, 0, 5}, 1, {{0, 0, 0}, {0, 0, -1}}, 0, INFINITY, &t));
  // Beyond t_max.
  EXPECT_FALSE(intersect_sphere({0, 0, -5}, 1, {{0, 0, 0}, {0, 0, -1}}, 0, 3.9, &t));
}

TEST(RaytracePrimitives, SphereOffAxisAnalyticRoot) {
  // Line x = 0.6, sphere radius 1 at the origin: hits z = ±0.8.
  double t = 0;
  ASSERT_TRUE(intersect_sphere({0, 0, 0}, 1, {{0.6, 0, 10}, {0, 0, -1}}, 0, INFINITY, &t));
  EXPECT_NEAR(t, 10 - 0.8, 1e-12);
}

TEST(RaytracePrimitives, FarSmallSphereSilhouetteIsExact) {
  // Ray Tracing Gems ch. 7's case: a small sphere far away. A ray passing at distance 0.999·r from
  // the center must hit and at 1.001·r must miss; b² − 4ac in double loses this at 10^8.
  const double r = 1.0, far = 1e8;
  const Vec3d c{0, 0, -far};
  double t = 0;
  auto ray_at = [&](double offset) { return Ray{{0, 0, 0}, normalize(Vec3d{offset, 0, -far})}; };
  EXPECT_TRUE(intersect_sphere(c, r, ray_at(0.999 * r), 0, INFINITY, &t));
  EXPECT_NEAR(t, far, 1.0);
  EXPECT_FALSE(intersect_sphere(c, r, ray_at(1.001 * r), 0, INFINITY, &t));
}

TEST(RaytracePrimitives, PlaneAnalytic) {
  // Plane y = −1 (n = (0,1,0), D = −1), ray from (0,1,0) along (0,−1,1): t = 2.
  double t = 0;
  ASSERT_TRUE(intersect_plane({0, 1, 0}, -1, {{0, 1, 0}, {0, -1, 1}}, 0, INFINITY, &t));
  EXPECT_DOUBLE_EQ(t, 2.0);
  EXPECT_FALSE(intersect_plane({0, 1, 0}, -1, {{0, 1, 0}, {1, 0, 0}}, 0, INFINITY, &t));  // parallel
  EXPECT_FALSE(intersect_plane({0, 1, 0}, -1, {{0, 1, 0}, {0, 1, 0}}, 0, INFINITY, &t));  // away
}

TEST(RaytracePrimitives, TriangleBarycentricsAndEdges) {
  const Vec3d v0{0, 0, 0}, v1{2, 0, 0}, v2{0, 2, 0};
  double t, u, v;
  ASSERT_TRUE(intersect_triangle(v0, v1 - v0, v2 - v0, {{0.5, 0.5, 3}, {0, 0, -1}}, 0, INFINITY, &t, &u, &v));
  EXPECT_DOUBLE_EQ(t, 3.0);
  EXPECT_DOUBLE_EQ(u, 0.25);
  EXPECT_DOUBLE_EQ(v, 0.25);
  // From behind (two-sided).
  EXPECT_TRUE(intersect_triangle(v0, v1 - v0, v2 - v0, {{0.5, 0.5, -3}, {0, 0, 1}}, 0, INFINITY, &t, &u, &v));
  // Just outside the hypotenuse x + y = 2.
  EXPECT_FALSE(intersect_triangle(v0, v1 - v0, v2 - v0, {{1.0001, 1.0, 3}, {0, 0, -1}}, 0, INFINITY, &t, &u, &v));
  EXPECT_FALSE(intersect_triangle(v0, v1 - v0, v2 - v0, {{-0.0001, 1.0, 3}, {0, 0, -1}}, 0, INFINITY, &t, &u, &v));
}

TEST(RaytracePrimitives, CylinderAnalytic) {
  // Cylinder of radius 1 around the z axis, z ∈ [0, 4]. Ray along −x at height 2, from x = 5.
  const Vec3d base{0, 0, 0}, axis{0, 0, 1};
  double t = 0;
  ASSERT_TRUE(intersect_cone(base, 1, axis, 4, 0, {{5, 0, 2}, {-1, 0, 0}}, 0, INFINITY, &t));
  EXPECT_NEAR(t, 4.0, 1e-12);
  const Vec3d n = cone_normal(base, axis, 0, {1, 0, 2});
  EXPECT_NEAR(n.x, 1, 1e-12);
  EXPECT_NEAR(n.z, 0, 1e-12);
  // Above the top: open surface, no cap.
  EXPECT_FALSE(intersect_cone(base, 1, axis, 4, 0, {{5, 0, 4.5}, {-1, 0, 0}}, 0, INFINITY, &t));
  // Straight down the axis: no hit (no end caps).
  EXPECT_FALSE(intersect_cone(base, 1, axis, 4, 0, {{0, 0, 10}, {0, 0, -1}}, 0, INFINITY, &t));
}

TEST(RaytracePrimitives, ConeAnalytic) {
  // Cone from radius 2 at z = 0 to radius 0 at z = 2 (slope −1). At height 1 the radius is 1, so a
  // ray along −x at z = 1 from x = 5 hits at x = 1 (t = 4) with normal (1, 0, 1)/√2.
  const Vec3d base{0, 0, 0}, axis{0, 0, 1};
  double t = 0;
  ASSERT_TRUE(intersect_cone(base, 2, axis, 2, -1, {{5, 0, 1}, {-1, 0, 0}}, 0, INFINITY, &t));
  EXPECT_NEAR(t, 4.0, 1e-12);
  const Vec3d n = cone_normal(base, axis, -1, {1, 0, 1});
  EXPECT_NEAR(n.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(n.z, std::sqrt(0.5), 1e-12);
  // Beyond the apex the mirrored nappe (z > 2) is not part of the surface.
  EXPECT_FALSE(intersect_cone(base, 2, axis, 2, -1, {{5, 0, 3}, {-1, 0, 0}}, 0, INFINITY, &t));
}
