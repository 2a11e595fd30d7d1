// The rotations lab's controls without drawing: the contract's action names and their keys, the
// teaching actions (reset, gimbal-lock demo, many random inputs, re-orthonormalisation), and the
// mouse-drag orbit of the camera.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "labs/rotations/rotations_lab.h"

namespace cglab {
namespace {

TEST(rotations_lab, DeclaresTheSixInputsWithKeys) {
  RotationsLab lab;
  const std::pair<const char*, const char*> expected[] = {{"+X", "x"}, {"-X", "X"}, {"+Y", "y"}, {"-Y", "Y"}, {"+Z", "z"}, {"-Z", "Z"}};
  for (const auto& [name, key] : expected) {
    const Action* a = lab.controls().find_action(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->key, key) << name;
  }
  for (const char* name : {"reset", "gimbal", "orthonormalize", "random1000"}) EXPECT_NE(lab.controls().find_action(name), nullptr) << name;
  EXPECT_THROW(lab.controls().invoke("+W"), Error);
}

TEST(rotations_lab, InputsTurnAllFourAndResetUndoesThem) {
  RotationsLab lab;
  lab.controls().invoke_all("+X -Y +Z +Z");
  EXPECT_EQ(lab.fleet().history().size(), 4u);
  EXPECT_EQ(lab.fleet().euler().angles_degrees(), (Vec3d{15, -15, 30}));
  EXPECT_NE(lab.fleet().local_matrix().matrix(), Mat4d::identity());
  EXPECT_NE(lab.fleet().world_matrix().matrix(), Mat4d::identity());
  EXPECT_NE(lab.fleet().quaternion().quaternion(), Quatd::identity());
  lab.controls().invoke("reset");
  EXPECT_TRUE(lab.fleet().history().empty());
  EXPECT_EQ(lab.fleet().euler().angles_degrees(), (Vec3d{0, 0, 0}));
  EXPECT_EQ(lab.fleet().world_matrix().matrix(), Mat4d::identity());
}

TEST(rotations_lab, GimbalDemoPutsTheEulerYAngleAtNinetyDegrees) {
  RotationsLab lab;
  lab.controls().invoke_all("+X +X gimbal");
  EXPECT_EQ(lab.fleet().euler().angles_degrees(), (Vec3d{0, 90, 0})) << "the demo starts from a reset";
  EXPECT_TRUE(lab.fleet().euler().gimbal_locked());
  EXPECT_NE(lab.status().find("gimbal lock"), std::string::npos);
}

TEST(rotations_lab, ReorthonormalizingKeepsDriftAtRoundOff) {
  RotationsLab drifting, repaired;
  repaired.controls().set("reorthonormalize=true");
  drifting.controls().invoke("random1000");
  repaired.controls().invoke("random1000");
  EXPECT_EQ(drifting.fleet().history().size(), 1000u);
  EXPECT_EQ(drifting.fleet().history(), repaired.fleet().history()) << "the same seeded batch";
  EXPECT_GT(drifting.fleet().worst_drift(), 1e-15) << "1000 double-precision products leave measurable drift";
  EXPECT_LT(drifting.fleet().worst_drift(), 1e-11);
  EXPECT_LE(repaired.fleet().worst_drift(), 4.5e-16);
  drifting.controls().invoke("orthonormalize");
  EXPECT_LE(drifting.fleet().worst_drift(), 4.5e-16);
  // Repair moves the orientation only by the drift itself.
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_NEAR(drifting.fleet().local_matrix().matrix().c[i], repaired.fleet().local_matrix().matrix().c[i], 1e-11);
}

TEST(rotations_lab, DraggingOrbitsTheCameraAndScrollingZooms) {
  RotationsLab lab;
  const Mat4d before = lab.view_matrix();
  const Vec3d centre = (lab.fleet().position(0) + lab.fleet().position(3)) * 0.5;
  const double distance_before = length(transform_point(before, centre));
  MouseEvent e;
  e.type = MouseEvent::Type::Move;  // moving without a press does nothing
  e.x = 300;
  EXPECT_FALSE(lab.mouse(e));
  e.type = MouseEvent::Type::Press;
  e.x = 100;
  e.y = 100;
  EXPECT_TRUE(lab.mouse(e));
  e.type = MouseEvent::Type::Move;
  e.x = 200;
  e.y = 140;
  EXPECT_TRUE(lab.mouse(e));
  e.type = MouseEvent::Type::Release;
  EXPECT_TRUE(lab.mouse(e));
  const Mat4d after = lab.view_matrix();
  EXPECT_NE(after, before);
  // An orbit keeps looking at the rectangle's centre from the same distance.
  EXPECT_NEAR(length(transform_point(after, centre)), distance_before, 1e-9);
  EXPECT_NEAR(transform_point(after, centre).x, 0, 1e-9);
  EXPECT_NEAR(transform_point(after, centre).y, 0, 1e-9);
  e.type = MouseEvent::Type::Scroll;
  e.scroll = 2;
  EXPECT_TRUE(lab.mouse(e));
  EXPECT_LT(length(transform_point(lab.view_matrix(), centre)), distance_before);
}

}  // namespace
}  // namespace cglab
