// core/math/orbit.h: the orbit eye against the closed form for up = +y, and for any up the
// invariants that define it (distance scaled, elevation added and clamped, azimuth about up).
#include "core/math/orbit.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace cglab {
namespace {

TEST(Orbit, EyeMatchesTheClosedFormForYUp) {
  const Vec3d center{1, 2, 3};
  for (double a : {-170.0, -45.0, 0.0, 30.0, 120.0})
    for (double e : {-80.0, -10.0, 0.0, 45.0, 88.0}) {
      const Vec3d eye = orbit_eye(center, {0, 1, 0}, {0, 0, 5}, a, e, 2.0);
      const double ar = radians(a), er = radians(e);
      const Vec3d expected =
          center + Vec3d{std::cos(er) * std::sin(ar), std::sin(er), std::cos(er) * std::cos(ar)} * 10.0;
      EXPECT_NEAR(length(eye - expected), 0.0, 1e-12) << a << " " << e;
    }
}

TEST(Orbit, EyeKeepsDistanceAddsElevationAndTurnsAboutUp) {
  Rng rng(7);
  for (int i = 0; i < 500; ++i) {
    const Vec3d up = normalize(Vec3d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
    const Vec3d offset{rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    const double a = rng.uniform(-180, 180), e = rng.uniform(-60, 60), scale = rng.uniform(0.1, 3);
    const Vec3d eye = orbit_eye({}, up, offset, a, e, scale, 85.0);
    EXPECT_NEAR(length(eye), length(offset) * scale, 1e-9);
    const double start = degrees(std::asin(dot(normalize(offset), up)));
    const double expected = std::clamp(start + e, -85.0, 85.0);
    EXPECT_NEAR(degrees(std::asin(std::clamp(dot(normalize(eye), up), -1.0, 1.0))), expected, 1e-7);
    // The horizontal part turned by exactly `a` about up.
    const Vec3d flat_before = normalize(offset - up * dot(offset, up)), flat_after = normalize(eye - up * dot(eye, up));
    const double turned = degrees(std::atan2(dot(cross(flat_before, flat_after), up), dot(flat_before, flat_after)));
    EXPECT_NEAR(std::remainder(turned - a, 360.0), 0.0, 1e-7);
  }
}

TEST(Orbit, DragTurnsAtTheOneRateAndStopsShortOfThePoles) {
  double a = 10, e = 0;
  orbit_by_drag(a, e, 25, -50);
  // Within rounding: 0.4 is not exact, and a compiler may fuse the multiply and subtract.
  EXPECT_NEAR(a, 10 - 25 * kOrbitDegreesPerPixel, 1e-12);
  EXPECT_NEAR(e, 50 * kOrbitDegreesPerPixel, 1e-12);
  orbit_by_drag(a, e, 0, -1000);
  EXPECT_DOUBLE_EQ(e, 89.0);
  EXPECT_DOUBLE_EQ(zoom_by_scroll(10, 2, 1, 100), 8.1);
  EXPECT_DOUBLE_EQ(zoom_by_scroll(10, -100, 1, 100), 100);
}

}  // namespace
}  // namespace cglab
