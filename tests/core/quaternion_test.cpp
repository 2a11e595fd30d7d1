// Quaternions of core/math/quat.h against Eigen: product, rotation of vectors, matrix conversions
// both ways, angle-axis, and slerp (with its constant angular speed checked directly).
#include "core/math/quat.h"
#include "math_oracle.h"

namespace cglab {
namespace {

using test::from_eigen;
using test::max_abs_diff;
using test::RandomInputs;
using test::rotation_distance;
using test::to_eigen;

TEST(CoreQuaternion, ProductRotationAndMatrixMatchEigen) {
  RandomInputs in(31);
  for (int i = 0; i < 5000; ++i) {
    const Quatd a = in.unit_quaternion(), b = in.unit_quaternion();
    const Quatd ab = a * b;
    const Eigen::Quaterniond eab = to_eigen(a) * to_eigen(b);
    ASSERT_LT(rotation_distance(ab, from_eigen(eab)), 1e-15);
    ASSERT_NEAR(ab.w, eab.w(), 1e-15);  // the product itself, not only its rotation
    const Vec3d v = in.vec3(-5, 5);
    ASSERT_LT(max_abs_diff(rotate(a, v), to_eigen(a) * to_eigen(v)), 1e-14);
    ASSERT_LT(max_abs_diff(to_matrix3(a), to_eigen(a).toRotationMatrix()), 1e-15);
    ASSERT_LT(rotation_distance(from_matrix(to_matrix3(a)), a), 1e-15);
    // q1·q2 applies q2 first.
    ASSERT_LT(max_abs_diff(rotate(ab, v), rotate(a, rotate(b, v))), 1e-14);
    ASSERT_LT(rotation_distance(a * inverse(a), Quatd::identity()), 1e-15);
    const Quatd scaled = a * 3.0;
    ASSERT_LT(rotation_distance(scaled * inverse(scaled), Quatd::identity()), 1e-15);
  }
}

TEST(CoreQuaternion, AxisAngleMatchesEigenAndHandlesZeroAxisAndAngle) {
  RandomInputs in(32);
  for (int i = 0; i < 3000; ++i) {
    const Vec3d u = in.unit_vec3();
    const double angle = in.uniform(1e-6, pi);
    const Quatd q = Quatd::from_axis_angle(u * 2.0, angle);
    ASSERT_LT(rotation_distance(q, from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(angle, to_eigen(u))))), 1e-15);
    const AxisAngle<double> a = to_axis_angle(q);
    ASSERT_NEAR(a.angle, angle, 1e-14);
    ASSERT_LT(max_abs_diff(a.axis, u), angle > 1e-3 ? 1e-13 : 1e-9);
    // The negated quaternion is the same rotation: same angle-axis.
    ASSERT_NEAR(to_axis_angle(-q).angle, angle, 1e-14);
  }
  EXPECT_EQ(Quatd::from_axis_angle(Vec3d{}, 1.0), Quatd::identity());
  const AxisAngle<double> zero = to_axis_angle(Quatd::identity());
  EXPECT_EQ(zero.angle, 0.0);
  EXPECT_EQ(zero.axis, Vec3d(1, 0, 0));
  // A tiny angle keeps its digits (acos(w) would round it to 0 or to 2e-8).
  const AxisAngle<double> tiny = to_axis_angle(Quatd::from_axis_angle({0, 0, 1}, 1e-12));
  EXPECT_NEAR(tiny.angle, 1e-12, 1e-27);
  EXPECT_EQ(normalize(Quatd(0, 0, 0, 0)), Quatd::identity());
}

TEST(CoreQuaternion, SlerpMatchesEigenAndTurnsAtConstantSpeed) {
  RandomInputs in(33);
  for (int i = 0; i < 3000; ++i) {
    const Quatd a = in.unit_quaternion(), b = in.unit_quaternion();
    const double t = in.uniform(0, 1);
    const Quatd s = slerp(a, b, t);
    ASSERT_LT(rotation_distance(s, from_eigen(to_eigen(a).slerp(t, to_eigen(b)))), 1e-13);
    ASSERT_NEAR(norm(s), 1, 1e-15);
    // The rotation angle from a to s is t times the (shorter) angle from a to b.
    const double total = to_axis_angle(conjugate(a) * b).angle;
    ASSERT_NEAR(to_axis_angle(conjugate(a) * s).angle, t * total, 1e-12);
    ASSERT_LT(rotation_distance(slerp(a, b, 0.0), a), 1e-15);
    ASSERT_LT(rotation_distance(slerp(a, b, 1.0), b), 1e-15);
  }
}

TEST(CoreQuaternion, SlerpBetweenNearlyEqualRotationsStaysUnitAndExact) {
  const Quatd a = Quatd::from_axis_angle({1, 2, 3}, 0.7);
  for (double gap : {1e-4, 1e-8, 1e-12, 1e-15, 0.0}) {
    const Quatd b = a * Quatd::from_axis_angle({0, 1, 0}, gap);
    const Quatd s = slerp(a, b, 0.25);
    EXPECT_NEAR(norm(s), 1, 1e-15) << gap;
    EXPECT_LT(rotation_distance(s, a * Quatd::from_axis_angle({0, 1, 0}, gap * 0.25)), 1e-15) << gap;
  }
  // The long way round is never taken: −b is the same rotation, the result must be too.
  const Quatd b = Quatd::from_axis_angle({0, 0, 1}, 0.5);
  EXPECT_LT(rotation_distance(slerp(a, -b, 0.5), slerp(a, b, 0.5)), 1e-15);
}

}  // namespace
}  // namespace cglab
