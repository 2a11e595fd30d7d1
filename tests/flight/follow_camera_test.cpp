// Follow camera (Assignment 3 Part I; docs/reference.md, "Flight"): C = Rd·Re·Td against its definition
// and against the spherical-coordinate position it must put the camera at.
#include <gtest/gtest.h>

#include "flight/follow_camera.h"
#include "flight/matrix_expect.h"

namespace cglab::flight {
namespace {

using flight_test::matrices_near;

TEST(FlightCamera, OffsetIsRdReTd) {
  for (const double az : {0.0, 35.0, -120.0})
    for (const double el : {0.0, 18.0, -40.0, 80.0}) {
      CameraState c;
      c.azimuth_deg = az;
      c.elevation_deg = el;
      c.distance = 7.5;
      EXPECT_TRUE(matrices_near(camera_offset(c), flight_test::camera_c(az, el, 7.5), 1e-12));
    }
}

TEST(FlightCamera, CameraSitsOnItsSphereAndLooksAtTheHelicopter) {
  CameraState c;
  c.azimuth_deg = 50;
  c.elevation_deg = 30;
  c.distance = 10;
  const Mat4d m = camera_offset(c);
  const double a = radians(50.0), e = radians(30.0);
  // Positive elevation raises the camera above the helicopter; azimuth turns it about y.
  const Vec3d expected{10 * std::cos(e) * std::sin(a), 10 * std::sin(e), 10 * std::cos(e) * std::cos(a)};
  EXPECT_NEAR(distance(m.translation(), expected), 0, 1e-12);
  // The camera looks down its −z: from its position straight at the helicopter's origin.
  const Vec3d back{m(0, 2), m(1, 2), m(2, 2)};
  EXPECT_NEAR(distance(back, normalize(expected)), 0, 1e-12);
  // No roll: the camera's x axis stays horizontal.
  EXPECT_NEAR(m(1, 0), 0, 1e-12);
}

TEST(FlightCamera, TranslatesWithTheHelicopterButDoesNotTurnWithIt) {
  CameraState c;
  const Mat4d pose = flight_test::moved(1, 2, 3) * flight_test::about_y(40) * flight_test::about_x(10);
  const Mat4d view = view_matrix(c, pose);
  EXPECT_TRUE(matrices_near(
      view * flight_test::position_only(pose) * flight_test::camera_c(c.azimuth_deg, c.elevation_deg, c.distance),
      Mat4d::identity(), 1e-12));
  // The same view whatever the helicopter's orientation.
  EXPECT_TRUE(matrices_near(view, view_matrix(c, flight_test::position_only(pose)), 1e-12));
  // Chasing, it turns as well: the body is then seen at exactly C⁻¹.
  c.chase = true;
  EXPECT_TRUE(matrices_near(view_matrix(c, pose) * pose * camera_offset(c), Mat4d::identity(), 1e-12));
}

// The teaching view's two readings: the factors are Rd, Re, Td by their
// definitions; translate-only puts the eye at the position plus the spherical offset in world
// axes, chase at the pose applied to that offset (so it turns with the helicopter); each view is
// the inverse of its T·C, and the one drawn is the one `chase` selects.
TEST(FlightCamera, BothReadingsPlaceTheEyeAsTheirDefinitionsSay) {
  CameraState c;
  c.azimuth_deg = -70;
  c.elevation_deg = 25;
  c.distance = 9;
  const Mat4d pose = flight_test::rows(0, 0, 1, 2, 0, 1, 0, 3, -1, 0, 0, -4);  // yawed 90 deg, at (2, 3, -4)
  const CameraReadings r = camera_readings(c, pose);
  EXPECT_TRUE(matrices_near(r.Rd, flight_test::about_y(-70), 1e-12));
  EXPECT_TRUE(matrices_near(r.Re, flight_test::about_x(-25), 1e-12));
  EXPECT_TRUE(matrices_near(r.Td, flight_test::rows(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 9), 1e-12));
  EXPECT_TRUE(matrices_near(r.C, r.Rd * r.Re * r.Td, 1e-12));
  const double a = radians(-70.0), e = radians(25.0);
  const Vec3d offset{9 * std::cos(e) * std::sin(a), 9 * std::sin(e), 9 * std::cos(e) * std::cos(a)};
  const Vec3d p{2, 3, -4};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.translate_only.eye[static_cast<std::size_t>(i)], (p + offset)[static_cast<std::size_t>(i)], 1e-12);
  const Vec3d turned{offset.z, offset.y, -offset.x};  // the pose's linear part applied to the offset
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(r.chase.eye[static_cast<std::size_t>(i)], (p + turned)[static_cast<std::size_t>(i)], 1e-12);
  EXPECT_TRUE(matrices_near(r.translate_only.T, flight_test::rows(1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 1, -4), 0));
  EXPECT_TRUE(matrices_near(r.chase.T, pose, 0));
  for (const auto* reading : {&r.translate_only, &r.chase})
    EXPECT_TRUE(matrices_near(reading->view * reading->TC, Mat4d::identity(), 1e-12));
  EXPECT_TRUE(matrices_near(r.translate_only.view, view_matrix(c, pose), 0));
  c.chase = true;
  EXPECT_TRUE(matrices_near(r.chase.view, view_matrix(c, pose), 0));
}

TEST(FlightCamera, ClampKeepsElevationAndDistanceInRange) {
  CameraState c;
  c.elevation_deg = 120;
  c.distance = -4;
  c.azimuth_deg = 725;
  c.clamp();
  EXPECT_EQ(c.elevation_deg, CameraState::kMaxElevation);
  EXPECT_EQ(c.distance, CameraState::kMinDistance);
  EXPECT_NEAR(c.azimuth_deg, 5, 1e-12);
}

TEST(FlightCamera, PerspectiveFollowsTheAspectRatio) {
  const Frustum f = perspective(60, 16.0 / 9.0, 0.5, 100);
  EXPECT_NEAR(f.top, 0.5 * std::tan(radians(30.0)), 1e-15);
  EXPECT_NEAR(f.bottom, -f.top, 1e-15);
  EXPECT_NEAR((f.right - f.left) / (f.top - f.bottom), 16.0 / 9.0, 1e-12);
  EXPECT_EQ(f.near, 0.5);
  EXPECT_EQ(f.far, 100);
}

}  // namespace
}  // namespace cglab::flight
