// The rotations lab's model without GL or EGL: the contract's action names and their
// keys, the teaching actions (reset, gimbal-lock demo, many random inputs, re-orthonormalisation),
// the orbit camera, the dump's model half, and the animated 15° turn against the
// independent Eigen reference: half-way through, each scheme shows its own half step, while the
// stored state has taken the whole step at once.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "eigen_bridge.h"
#include "labs/rotations/model/rotations_model.h"
#include "reference_rotations.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

namespace ref = rotations::reference;
using rotations::test_support::max_difference;
using rotations::test_support::to_eigen;

TEST(RotationsLab, DeclaresTheSixInputsWithKeys) {
  RotationsModel lab(test_lab_context());
  const std::pair<const char*, const char*> expected[] = {{"+X", "x"}, {"-X", "X"}, {"+Y", "y"},
                                                          {"-Y", "Y"}, {"+Z", "z"}, {"-Z", "Z"}};
  for (const auto& [name, key] : expected) {
    const Action* a = lab.controls().find_action(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->key, key) << name;
  }
  for (const char* name : {"reset", "gimbal", "orthonormalize", "random1000"})
    EXPECT_NE(lab.controls().find_action(name), nullptr) << name;
  EXPECT_THROW(lab.controls().invoke("+W"), Error);
}

TEST(RotationsLab, InputsTurnAllFourAndResetUndoesThem) {
  RotationsModel lab(test_lab_context());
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

TEST(RotationsLab, GimbalDemoPutsTheEulerYAngleAtNinetyDegrees) {
  RotationsModel lab(test_lab_context());
  lab.controls().invoke_all("+X +X gimbal");
  EXPECT_EQ(lab.fleet().euler().angles_degrees(), (Vec3d{0, 90, 0})) << "the demo starts from a reset";
  EXPECT_TRUE(lab.fleet().euler().gimbal_locked());
  EXPECT_NE(lab.status().find("gimbal lock"), std::string::npos);
}

TEST(RotationsLab, ReorthonormalizingKeepsDriftAtRoundOff) {
  RotationsModel drifting(test_lab_context()), repaired(test_lab_context());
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

TEST(RotationsLab, OrbitingKeepsLookingAtTheCentreAndZoomingMovesCloser) {
  RotationsModel lab(test_lab_context());
  const Mat4d before = lab.view_matrix();
  const Vec3d centre = (lab.fleet().position(0) + lab.fleet().position(3)) * 0.5;
  const double distance_before = length(transform_point(before, centre));
  lab.orbit(100, 40);
  const Mat4d after = lab.view_matrix();
  EXPECT_NE(after, before);
  // An orbit keeps looking at the rectangle's centre from the same distance.
  EXPECT_NEAR(length(transform_point(after, centre)), distance_before, 1e-9);
  EXPECT_NEAR(transform_point(after, centre).x, 0, 1e-9);
  EXPECT_NEAR(transform_point(after, centre).y, 0, 1e-9);
  lab.zoom(2);
  EXPECT_NEAR(length(transform_point(lab.view_matrix(), centre)), distance_before * 0.81, 1e-9);
}

TEST(RotationsLab, InspectWritesTheInputsInOrder) {
  RotationsModel lab(test_lab_context());
  lab.controls().invoke_all("+X -Y +Z");
  EXPECT_EQ(inspected_json(lab), R"({"inputs":["+X","-Y","+Z"]})");
}

// Helicopter i's rotation as its display calls build it (no position: the calls' linear part).
Eigen::Matrix3d displayed(const RotationsModel& lab, std::size_t i) {
  return to_eigen(rotations::compose(lab.display_calls(i))).topLeftCorner<3, 3>();
}

TEST(RotationsLab, AnimatedTurnShowsEachSchemesHalfStepHalfWay) {
  RotationsModel lab(test_lab_context());
  lab.controls().invoke_all("+Y +Z");
  lab.controls().set("animate=true");
  lab.controls().invoke("-X");
  const std::vector<ref::Step> before = {{1, 1}, {2, 1}};
  std::vector<ref::Step> half = before, after = before;
  half.push_back({0, -0.5});
  after.push_back({0, -1});
  // The stored state took the exact step at once.
  EXPECT_EQ(lab.fleet().euler().angles_degrees(), (Vec3d{-15, 15, 15}));
  EXPECT_LT(max_difference(to_eigen(lab.fleet().local_matrix().matrix()).topLeftCorner<3, 3>(), ref::local(after)),
            1e-12);
  ASSERT_TRUE(lab.animating());
  // At the start the picture still shows the state before the turn…
  const Eigen::Matrix3d start[4] = {ref::euler(before), ref::local(before), ref::world(before),
                                    ref::quaternion(before)};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(max_difference(displayed(lab, i), start[i]), 1e-9) << i;
  // …half-way (the easing is symmetric) each scheme's own half step…
  lab.update(RotationsModel::kTurnSeconds / 2);
  EXPECT_NEAR(lab.turn_fraction(), 0.5, 1e-12);
  const Eigen::Matrix3d middle[4] = {ref::euler(half), ref::local(half), ref::world(half), ref::quaternion(half)};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(max_difference(displayed(lab, i), middle[i]), 1e-9) << i;
  // The Euler, local and world helicopters pass through different orientations on the way.
  EXPECT_GT(max_difference(middle[0], middle[1]), 0.01);
  EXPECT_GT(max_difference(middle[1], middle[2]), 0.01);
  // …and at the end exactly the stored state's calls.
  lab.update(RotationsModel::kTurnSeconds / 2);
  EXPECT_FALSE(lab.animating());
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(rotations::compose(lab.display_calls(i)), rotations::compose(lab.fleet().modeling_calls(i)));
}

TEST(RotationsLab, HeadlessPicturesAndUnanimatedTurnsShowTheStoredState) {
  RotationsModel lab(test_lab_context());
  lab.controls().invoke("+X");
  EXPECT_FALSE(lab.animating()) << "the animation is off by default";
  lab.controls().set("animate=true");
  lab.set_offline(true);
  lab.controls().invoke("+Y");
  EXPECT_FALSE(lab.animating()) << "headless shots show the stored state";
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(rotations::compose(lab.display_calls(i)), rotations::compose(lab.fleet().modeling_calls(i)));
  const Action* toggle = lab.controls().find_action("animate.toggle");
  ASSERT_NE(toggle, nullptr);
  EXPECT_EQ(toggle->key, "m");
  const Action* stack = lab.controls().find_action("view.stack.toggle");
  ASSERT_NE(stack, nullptr);
  EXPECT_EQ(stack->key, "k");
  EXPECT_FALSE(lab.show_stack());
  lab.controls().invoke("view.stack.toggle");
  EXPECT_TRUE(lab.show_stack());
}

}  // namespace
}  // namespace cglab
