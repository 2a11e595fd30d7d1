// Flying one helicopter (Assignment 3 Part I): turns about the *current* local axes
// (pose ← pose·R), forward along the current nose (−z), subpart joints, rotor animation.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "flight/helicopter_state.h"
#include "flight/matrix_expect.h"

namespace cglab::flight {
namespace {

using flight_test::matrices_near;

const helicopter::Model& model() {
  static const helicopter::Model m = helicopter::make_helicopter_model();
  return m;
}

TEST(FlightHelicopter, TurnsPostMultiplyAboutLocalAxes) {
  HelicopterState h(model(), flight_test::moved(1, 2, 3));
  Mat4d expected = flight_test::moved(1, 2, 3);
  h.yaw(90);
  expected = expected * flight_test::about_y(90);
  h.pitch(20);
  expected = expected * flight_test::about_x(20);
  h.roll(-35);
  expected = expected * flight_test::about_z(-35);
  EXPECT_TRUE(matrices_near(h.pose, expected, 1e-12));
}

TEST(FlightHelicopter, PitchUpRaisesTheNoseAndYawLeftTurnsItLeft) {
  HelicopterState h(model(), Mat4d::identity());
  h.pitch(10);
  const Vec3d nose = -Vec3d{h.pose(0, 2), h.pose(1, 2), h.pose(2, 2)};
  EXPECT_GT(nose.y, 0.1);
  HelicopterState g(model(), Mat4d::identity());
  g.yaw(10);
  const Vec3d heading = -Vec3d{g.pose(0, 2), g.pose(1, 2), g.pose(2, 2)};
  EXPECT_LT(heading.x, -0.1);  // left of a nose pointing along −z is −x
}

TEST(FlightHelicopter, ForwardMovesAlongTheCurrentNose) {
  HelicopterState h(model(), flight_test::moved(0, 3, 0));
  h.yaw(30);
  h.pitch(-15);
  const Vec3d before = h.pose.translation();
  const Vec3d nose = -Vec3d{h.pose(0, 2), h.pose(1, 2), h.pose(2, 2)};
  h.forward(2.5);
  EXPECT_NEAR(distance(h.pose.translation(), before + nose * 2.5), 0, 1e-12);
  h.forward(-2.5);
  EXPECT_NEAR(distance(h.pose.translation(), before), 0, 1e-12);
}

TEST(FlightHelicopter, ThousandsOfTurnsStayRigid) {
  HelicopterState h(model(), Mat4d::identity());
  Rng rng(7);
  for (int i = 0; i < 5000; ++i) {
    const double a = rng.uniform(-10.0, 10.0);
    switch (i % 3) {
      case 0:
        h.pitch(a);
        break;
      case 1:
        h.yaw(a);
        break;
      default:
        h.roll(a);
        break;
    }
  }
  const Mat3d r = h.pose.linear();
  EXPECT_TRUE(matrices_near(Mat4d::from_linear(transpose(r) * r), Mat4d::identity(), 1e-12));
  EXPECT_NEAR(determinant(r), 1.0, 1e-12);
}

TEST(FlightHelicopter, AFullCircleOfYawsComesBack) {
  HelicopterState h(model(), flight_test::moved(4, 5, 6));
  for (int i = 0; i < 72; ++i) h.yaw(5);
  EXPECT_TRUE(matrices_near(h.pose, flight_test::moved(4, 5, 6), 1e-9));
}

TEST(FlightHelicopter, SubpartsMoveWithinLimitsAndRotorsSpinWhenAnimated) {
  HelicopterState h(model(), Mat4d::identity());
  const std::size_t door = model().find("door"), rotor = model().find("rotor"), tail = model().find("tail_rotor");
  for (int i = 0; i < 20; ++i) h.move_part(model(), door, 15);
  EXPECT_EQ(h.angles_deg[door], model().parts[door].joint.max_deg);
  h.rotors_spinning = true;
  h.update(model(), 0.1);
  EXPECT_NEAR(h.angles_deg[rotor], h.rotor_speed_dps * 0.1, 1e-9);
  EXPECT_NEAR(h.angles_deg[tail], 3 * h.rotor_speed_dps * 0.1, 1e-9);
  h.rotors_spinning = false;
  const double before = h.angles_deg[rotor];
  h.update(model(), 0.5);
  EXPECT_EQ(h.angles_deg[rotor], before);
}

}  // namespace
}  // namespace cglab::flight
