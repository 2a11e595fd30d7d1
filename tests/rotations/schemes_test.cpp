// The four orientation schemes of Assignment 2 against independent Eigen compositions of the same
// inputs: the matrices their GL call lists build, helicopter 2 = helicopter 4, helicopter 1 ≠ 2
// after non-commuting inputs, the rectangle of positions, the calls each scheme may use, the
// precomputed update quaternions, gimbal lock, and drift repair.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "eigen_bridge.h"
#include "reference_rotations.h"
#include "rotations/helicopter_fleet.h"

namespace cglab::rotations {
namespace {

namespace ref = reference;
using test_support::to_eigen;

void apply_all(HelicopterFleet& fleet, const std::vector<ref::Step>& steps) {
  for (const auto& s : steps) {
    const auto input = parse_input(ref::name(s));
    ASSERT_TRUE(input.has_value());
    fleet.apply(*input);
  }
}

TEST(RotationsInput, NamesParseAndRoundTrip) {
  for (const auto& input : all_inputs()) {
    const auto parsed = parse_input(input.name());
    ASSERT_TRUE(parsed.has_value()) << input.name();
    EXPECT_EQ(*parsed, input);
  }
  EXPECT_EQ(parse_input("+y")->name(), "+Y");
  for (const char* bad : {"", "X", "+W", "*X", "+XX", "++"}) EXPECT_FALSE(parse_input(bad).has_value()) << bad;
}

TEST(RotationsInput, PlusIsCounterClockwiseLookingDownTheAxis) {
  // Looking down +Z toward the origin, counter-clockwise carries +X toward +Y; likewise Y→Z about X
  // and Z→X about Y.
  const Vec3d moved_x = transform_direction(input_matrix(*parse_input("+Z")), Vec3d{1, 0, 0});
  EXPECT_GT(moved_x.y, 0.25);
  const Vec3d moved_y = transform_direction(input_matrix(*parse_input("+X")), Vec3d{0, 1, 0});
  EXPECT_GT(moved_y.z, 0.25);
  const Vec3d moved_z = transform_direction(input_matrix(*parse_input("+Y")), Vec3d{0, 0, 1});
  EXPECT_GT(moved_z.x, 0.25);
  EXPECT_NEAR(std::acos(moved_x.x) * 180 / M_PI, 15.0, 1e-12);
}

TEST(RotationsSchemes, CallListsBuildTheIndependentlyComposedModelingMatrices) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const auto steps = ref::random_steps(seed, 1 + static_cast<int>(seed % 23));
    HelicopterFleet fleet;
    apply_all(fleet, steps);
    const Eigen::Matrix3d expected[4] = {ref::euler(steps), ref::local(steps), ref::world(steps),
                                         ref::quaternion(steps)};
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Matrix4d want = ref::placed(to_eigen(fleet.position(i)), expected[i]);
      const Eigen::Matrix4d got = to_eigen(compose(fleet.modeling_calls(i)));
      EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-12)
          << fleet.orientation(i).scheme() << " after " << ref::names(steps) << "\n"
          << got << "\nwant\n"
          << want;
      EXPECT_LT((to_eigen(fleet.orientation(i).rotation()) - expected[i]).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(RotationsSchemes, LocalMatrixAndQuaternionAlwaysAgree) {
  for (unsigned seed = 100; seed < 140; ++seed) {
    HelicopterFleet fleet;
    const auto steps = ref::random_steps(seed, 60);
    for (const auto& s : steps) {
      fleet.apply(*parse_input(ref::name(s)));
      const Eigen::Matrix3d local = to_eigen(fleet.local_matrix().rotation());
      const Eigen::Matrix3d quat = to_eigen(fleet.quaternion().rotation());
      ASSERT_LT((local - quat).cwiseAbs().maxCoeff(), 1e-12) << ref::names(steps);
    }
  }
}

TEST(RotationsSchemes, EulerDiffersFromLocalAfterNonCommutingInputs) {
  HelicopterFleet fleet;
  apply_all(fleet, {{1, 1}, {0, 1}});  // +Y then +X: Euler builds Rx·Ry, the local matrix Ry·Rx
  EXPECT_GT((to_eigen(fleet.euler().rotation()) - to_eigen(fleet.local_matrix().rotation())).cwiseAbs().maxCoeff(),
            0.01);
  // …and the world matrix differs from the local one as soon as two inputs do not commute.
  EXPECT_GT(
      (to_eigen(fleet.world_matrix().rotation()) - to_eigen(fleet.local_matrix().rotation())).cwiseAbs().maxCoeff(),
      0.01);

  // Inputs arriving in X, Y, Z order are exactly the intrinsic X-Y-Z Euler sequence, so there the
  // Euler and local-matrix helicopters coincide — the reason the stored angles are "X-Y-Z Euler".
  HelicopterFleet ordered;
  apply_all(ordered, {{0, 1}, {0, 1}, {1, -1}, {2, 1}});
  EXPECT_LT((to_eigen(ordered.euler().rotation()) - to_eigen(ordered.local_matrix().rotation())).cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(RotationsSchemes, EulerAnglesAreTheRunningSumsOfTheInputs) {
  HelicopterFleet fleet;
  const auto steps = ref::random_steps(7, 50);
  apply_all(fleet, steps);
  double sums[3] = {0, 0, 0};
  for (const auto& s : steps) sums[s.axis] += 15 * s.sign;
  const Vec3d& a = fleet.euler().angles_degrees();
  EXPECT_EQ(a.x, sums[0]);
  EXPECT_EQ(a.y, sums[1]);
  EXPECT_EQ(a.z, sums[2]);
}

TEST(RotationsSchemes, PositionsFormARectangleStartingAtTheOriginAndTheXAxis) {
  HelicopterFleet fleet({7, 5});
  const Eigen::Vector3d p1 = to_eigen(fleet.position(0)), p2 = to_eigen(fleet.position(1)),
                        p3 = to_eigen(fleet.position(2)), p4 = to_eigen(fleet.position(3));
  EXPECT_EQ(p1, Eigen::Vector3d::Zero());
  EXPECT_GT(p2.x(), 0);
  EXPECT_EQ(p2.y(), 0);
  EXPECT_EQ(p2.z(), 0);
  // Helicopter 3 sits on one other principal axis.
  EXPECT_EQ(p3.x(), 0);
  EXPECT_EQ((p3.array() != 0).count(), 1);
  EXPECT_NEAR((p2 - p1).dot(p3 - p1), 0, 1e-15);
  EXPECT_LT((p4 - (p2 + p3 - p1)).norm(), 1e-15);
  EXPECT_THROW(HelicopterFleet(Vec2d{0, 5}), Error);
}

TEST(RotationsSchemes, EachSchemeUsesOnlyTheGlCallsTheAssignmentAllows) {
  HelicopterFleet fleet;
  apply_all(fleet, ref::random_steps(3, 9));
  using Op = GlCall::Op;
  const auto euler = fleet.modeling_calls(0);
  ASSERT_EQ(euler.size(), 3u);  // at the world origin: no translation at all
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(euler[k].op, Op::Rotate);
    EXPECT_EQ(to_eigen(euler[k].vector), Eigen::Vector3d::Unit(static_cast<int>(k))) << "X, then Y, then Z";
  }
  const auto local = fleet.modeling_calls(1);
  ASSERT_EQ(local.size(), 2u);
  EXPECT_EQ(local[0].op, Op::Translate);
  EXPECT_EQ(local[1].op, Op::MultMatrix);
  EXPECT_EQ(local[1].matrix, fleet.local_matrix().matrix());

  const auto world = fleet.modeling_calls(2);
  ASSERT_EQ(world.size(), 1u);  // no glTranslatef: the position rides in column 4
  EXPECT_EQ(world[0].op, Op::MultMatrix);
  const Mat4d& stored = fleet.world_matrix().matrix();
  EXPECT_EQ(stored.translation(), (Vec3d{0, 0, 0})) << "the position must never enter the stored orientation";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(world[0].matrix(r, c), stored(r, c));
  EXPECT_EQ(world[0].matrix.translation(), fleet.position(2));
  EXPECT_EQ(world[0].matrix(3, 3), 1.0);

  const auto quat = fleet.modeling_calls(3);
  ASSERT_EQ(quat.size(), 2u);
  EXPECT_EQ(quat[0].op, Op::Translate);
  EXPECT_EQ(quat[1].op, Op::Rotate);
  EXPECT_EQ(quat[0].text().rfind("glTranslatef(", 0), 0u);
  EXPECT_EQ(quat[1].text().rfind("glRotatef(", 0), 0u);
}

TEST(RotationsSchemes, QuaternionStartsAtOneAndUsesTheLectureUpdates) {
  QuaternionOrientation q;
  EXPECT_EQ(q.quaternion(), (Quatd{1, 0, 0, 0}));
  const double c = std::cos(7.5 * M_PI / 180), s = std::sin(7.5 * M_PI / 180);
  const Quatd minus_y = q.update(*parse_input("-Y"));
  EXPECT_NEAR(minus_y.w, c, 1e-15);
  EXPECT_NEAR(minus_y.x, 0, 1e-15);
  EXPECT_NEAR(minus_y.y, -s, 1e-15);
  EXPECT_NEAR(minus_y.z, 0, 1e-15);
  q.apply(*parse_input("+Z"));
  q.apply(*parse_input("+Z"));
  const auto aa = q.axis_angle_degrees();
  EXPECT_NEAR(aa.angle, 30, 1e-12);
  EXPECT_NEAR(aa.axis.z, 1, 1e-12);
  // At the identity glRotatef still gets a valid axis.
  q.reset();
  EXPECT_EQ(q.axis_angle_degrees().angle, 0);
  EXPECT_EQ(length(q.axis_angle_degrees().axis), 1);
}

TEST(RotationsSchemes, GimbalLockMakesXAndZTheSameTurnForTheEulerHelicopter) {
  HelicopterFleet locked_x, locked_z;
  for (int i = 0; i < 6; ++i) {
    locked_x.apply(*parse_input("+Y"));
    locked_z.apply(*parse_input("+Y"));
  }
  EXPECT_TRUE(locked_x.euler().gimbal_locked());
  locked_x.apply(*parse_input("+X"));
  locked_z.apply(*parse_input("+Z"));
  // Different stored angles, same orientation: one degree of freedom is lost.
  EXPECT_NE(locked_x.euler().angles_degrees(), locked_z.euler().angles_degrees());
  EXPECT_LT((to_eigen(locked_x.euler().rotation()) - to_eigen(locked_z.euler().rotation())).cwiseAbs().maxCoeff(),
            1e-12);
  // The local-matrix helicopter keeps all three: there +X and +Z still differ.
  EXPECT_GT((to_eigen(locked_x.local_matrix().rotation()) - to_eigen(locked_z.local_matrix().rotation()))
                .cwiseAbs()
                .maxCoeff(),
            0.1);

  HelicopterFleet free;
  free.apply(*parse_input("+Y"));
  EXPECT_FALSE(free.euler().gimbal_locked());
}

TEST(RotationsDrift, MeasuresAndRepairsNonOrthonormalMatrices) {
  LocalMatrixOrientation m;
  Mat4d skewed = Mat4d::identity();
  skewed(0, 1) = 1e-3;  // column y leans toward x
  m.set_matrix(skewed);
  EXPECT_NEAR(m.drift(), 1e-3, 1e-9);
  m.repair();
  EXPECT_LT(m.drift(), 1e-15);
  EXPECT_NEAR(determinant(m.matrix().linear()), 1, 1e-15);
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_NEAR(m.matrix().c[i], skewed.c[i], 1e-3) << "repair moves it only a little";

  QuaternionOrientation q;
  q.set_quaternion({0, 0, 2, 0});
  EXPECT_DOUBLE_EQ(q.drift(), 1.0);
  const Eigen::Matrix3d before = to_eigen(q.rotation());
  q.repair();
  EXPECT_LT(q.drift(), 1e-15);
  EXPECT_LT((to_eigen(q.rotation()) - before).cwiseAbs().maxCoeff(), 1e-15) << "renormalising keeps the orientation";
}

TEST(RotationsDrift, StaysSmallOverManyInputsAndRepairKeepsOrientation) {
  HelicopterFleet fleet;
  const auto steps = ref::random_steps(11, 5000);
  apply_all(fleet, steps);
  EXPECT_LT(fleet.worst_drift(), 1e-10);
  const Eigen::Matrix3d before = to_eigen(fleet.local_matrix().rotation());
  fleet.repair();
  EXPECT_LT(fleet.worst_drift(), 1e-15);
  EXPECT_LT((to_eigen(fleet.local_matrix().rotation()) - before).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((to_eigen(fleet.local_matrix().rotation()) - ref::local(steps)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(fleet.history().size(), steps.size());
  fleet.reset();
  EXPECT_TRUE(fleet.history().empty());
  EXPECT_EQ(fleet.local_matrix().matrix(), Mat4d::identity());
  EXPECT_EQ(fleet.quaternion().quaternion(), Quatd::identity());
}

}  // namespace
}  // namespace cglab::rotations
