// Surface generators checked against independent computations: the superquadric's implicit
// equation and its numerical gradient, finite-difference tangents, analytic volumes (divergence
// theorem), and closedness (the enclosed volume does not depend on the reference point).
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/surfaces.h"

namespace cglab::geometry {
namespace {

double implicit(const SuperellipsoidShape& s, const Vec3d& p) {
  const double e1 = s.exponent_ns, e2 = s.exponent_ew;
  const double xy = std::pow(std::abs(p.x / s.radii.x), 2 / e2) + std::pow(std::abs(p.y / s.radii.y), 2 / e2);
  return std::pow(xy, e2 / e1) + std::pow(std::abs(p.z / s.radii.z), 2 / e1);
}

// Signed volume by the divergence theorem with the reference point `o`.
double volume(const Mesh& m, const Vec3d& o = {}) {
  double v = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vec3d a = Vec3d(m.vertices[m.indices[t]].position) - o;
    const Vec3d b = Vec3d(m.vertices[m.indices[t + 1]].position) - o;
    const Vec3d c = Vec3d(m.vertices[m.indices[t + 2]].position) - o;
    v += dot(a, cross(b, c)) / 6;
  }
  return v;
}

TEST(HelicopterSurfaces, SuperellipsoidPointsLieOnTheImplicitSurface) {
  const SuperellipsoidShape s{{0.75, 0.8, 1.6}, 0.7, 0.8, 0};
  for (double u = 0.01; u < 1; u += 0.07)
    for (double v = 0.02; v < 1; v += 0.06) EXPECT_NEAR(implicit(s, superellipsoid_point(s, u, v).position), 1.0, 1e-9);
}

TEST(HelicopterSurfaces, SuperellipsoidNormalsMatchTheNumericalGradient) {
  const SuperellipsoidShape s{{0.75, 0.8, 1.6}, 0.7, 0.8, 0};
  const double h = 1e-6;
  for (double u = 0.03; u < 1; u += 0.09)
    for (double v = 0.1; v < 0.95; v += 0.1) {
      const SurfacePoint sp = superellipsoid_point(s, u, v);
      const Vec3d p = sp.position;
      const Vec3d grad{(implicit(s, p + Vec3d{h, 0, 0}) - implicit(s, p - Vec3d{h, 0, 0})) / (2 * h),
                       (implicit(s, p + Vec3d{0, h, 0}) - implicit(s, p - Vec3d{0, h, 0})) / (2 * h),
                       (implicit(s, p + Vec3d{0, 0, h}) - implicit(s, p - Vec3d{0, 0, h})) / (2 * h)};
      EXPECT_GT(dot(normalize(sp.normal), normalize(grad)), 1 - 1e-6) << u << " " << v;
    }
}

TEST(HelicopterSurfaces, TaperedNormalsArePerpendicularToFiniteDifferenceTangents) {
  const SuperellipsoidShape s{{0.75, 0.8, 1.6}, 0.7, 0.8, 0.25};
  const double h = 1e-6;
  for (double u = 0.03; u < 1; u += 0.09)
    for (double v = 0.1; v < 0.95; v += 0.1) {
      const Vec3d n = normalize(superellipsoid_point(s, u, v).normal);
      const Vec3d du =
          normalize(superellipsoid_point(s, u + h, v).position - superellipsoid_point(s, u - h, v).position);
      const Vec3d dv =
          normalize(superellipsoid_point(s, u, v + h).position - superellipsoid_point(s, u, v - h).position);
      EXPECT_NEAR(dot(n, du), 0, 1e-5);
      EXPECT_NEAR(dot(n, dv), 0, 1e-5);
      // Outward: away from the polar axis at mid-latitudes.
      const Vec3d p = superellipsoid_point(s, u, v).position;
      EXPECT_GT(dot(n, p), 0);
    }
}

TEST(HelicopterSurfaces, ClosedMeshesEncloseTheirAnalyticVolumeWithOutwardWinding) {
  const double r = 0.7;
  const Mesh ball = sphere(r, 64, 48);
  EXPECT_NEAR(volume(ball), 4.0 / 3.0 * pi * r * r * r, 0.01 * 4.0 / 3.0 * pi * r * r * r);
  EXPECT_NEAR(volume(ball, {3, -2, 5}), volume(ball), 1e-4);  // closed: no dependence on the origin
  const Mesh slab = box({0.5, 2.0, 3.0});
  EXPECT_NEAR(volume(slab), 3.0, 1e-6);
  EXPECT_NEAR(volume(slab, {1, 1, 1}), 3.0, 1e-5);
  const Mesh tube = cylinder(0.3, 2.0, 64);
  EXPECT_NEAR(volume(tube), pi * 0.09 * 2.0, 0.005 * pi * 0.09 * 2.0);
  EXPECT_NEAR(volume(tube, {-1, 4, 2}), volume(tube), 1e-4);
}

TEST(HelicopterSurfaces, NormalsAreUnitAndSmoothWithinPolygons) {
  const Mesh m = superellipsoid({{0.75, 0.8, 1.6}, 0.7, 0.8, 0.25}, 48, 32);
  for (const auto& v : m.vertices) EXPECT_NEAR(length(Vec3d(v.normal)), 1.0, 1e-6);
  std::size_t smooth = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const auto& a = m.vertices[m.indices[t]].normal;
    const auto& b = m.vertices[m.indices[t + 1]].normal;
    const auto& c = m.vertices[m.indices[t + 2]].normal;
    if (!(a == b) || !(b == c)) ++smooth;
  }
  EXPECT_EQ(smooth, m.triangle_count());
}

TEST(HelicopterSurfaces, TextureCoordinatesCoverTheUnitSquare) {
  const Mesh m = sphere(1, 16, 8);
  const Bounds b = bounds(m);
  EXPECT_NEAR(b.max.x, 1, 1e-6);
  float umin = 1, umax = 0, vmin = 1, vmax = 0;
  for (const auto& v : m.vertices) {
    umin = std::min(umin, v.uv.x);
    umax = std::max(umax, v.uv.x);
    vmin = std::min(vmin, v.uv.y);
    vmax = std::max(vmax, v.uv.y);
  }
  EXPECT_EQ(umin, 0.f);
  EXPECT_EQ(umax, 1.f);
  EXPECT_EQ(vmin, 0.f);
  EXPECT_EQ(vmax, 1.f);
}

TEST(HelicopterSurfaces, TransformedMirrorKeepsOutwardWinding) {
  const Mesh m = transformed(box({1, 2, 3}), scale(Vec3d{-1, 1, 1}));
  EXPECT_NEAR(volume(m), 6.0, 1e-6);
  for (const auto& v : m.vertices) EXPECT_NEAR(length(Vec3d(v.normal)), 1.0, 1e-6);
}

}  // namespace
}  // namespace cglab::geometry
