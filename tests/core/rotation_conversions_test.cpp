// The rotation conversions of core/math/rotation.h against Eigen and GLM on thousands of random
// rotations, plus the singular cases (angle 0, angle 180°, gimbal lock and its neighbourhood) and
// round trips through every description.
#include <glm/gtx/euler_angles.hpp>

#include "core/math/rotation.h"
#include "math_oracle.h"

namespace cglab {
namespace {

using test::max_abs_diff;
using test::RandomInputs;
using test::rotation_distance;
using test::to_eigen;

Eigen::Matrix3d eigen_rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}
const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();

Mat3d glm_to_mat3(const glm::dmat4& g) { return test::from_glm(g).linear(); }

TEST(CoreRotation, AngleSetsComposeAsDocumented) {
  RandomInputs in(21);
  for (int i = 0; i < 3000; ++i) {
    const double x = in.uniform(-4, 4), y = in.uniform(-4, 4), z = in.uniform(-4, 4);
    // Fixed: world X first, then world Y, then world Z — later rotations on the left.
    const Eigen::Matrix3d fixed = eigen_rotation(z, Z) * eigen_rotation(y, Y) * eigen_rotation(x, X);
    ASSERT_LT(max_abs_diff(to_matrix3(XyzFixedd{x, y, z}), fixed), 1e-15);
    ASSERT_LT(max_abs_diff(to_matrix3(XyzFixedd{x, y, z}), glm_to_mat3(glm::eulerAngleZYX(z, y, x))), 1e-15);
    // Euler: rotating axes — later rotations on the right.
    const Eigen::Matrix3d euler = eigen_rotation(x, X) * eigen_rotation(y, Y) * eigen_rotation(z, Z);
    ASSERT_LT(max_abs_diff(to_matrix3(XyzEulerd{x, y, z}), euler), 1e-15);
    ASSERT_LT(max_abs_diff(to_matrix3(XyzEulerd{x, y, z}), glm_to_mat3(glm::eulerAngleXYZ(x, y, z))), 1e-15);
    // Quaternion forms describe the same rotations.
    ASSERT_LT(rotation_distance(to_quaternion(XyzFixedd{x, y, z}), test::from_eigen(Eigen::Quaterniond(fixed))), 1e-15);
    ASSERT_LT(rotation_distance(to_quaternion(XyzEulerd{x, y, z}), test::from_eigen(Eigen::Quaterniond(euler))), 1e-15);
  }
}

// Inside the canonical ranges (y strictly inside ±90°) the angles are unique, so extraction must
// give back exactly the angles the matrix was built from.
TEST(CoreRotation, AngleExtractionReturnsTheGeneratingAngles) {
  RandomInputs in(22);
  for (int i = 0; i < 5000; ++i) {
    const double x = in.uniform(-3.14, 3.14), y = in.uniform(-1.57, 1.57), z = in.uniform(-3.14, 3.14);
    const XyzFixedd f = xyz_fixed_from_matrix(to_matrix3(XyzFixedd{x, y, z}));
    ASSERT_NEAR(f.x, x, 1e-11);
    ASSERT_NEAR(f.y, y, 1e-11);
    ASSERT_NEAR(f.z, z, 1e-11);
    const XyzEulerd e = xyz_euler_from_matrix(to_matrix3(XyzEulerd{x, y, z}));
    ASSERT_NEAR(e.x, x, 1e-11);
    ASSERT_NEAR(e.y, y, 1e-11);
    ASSERT_NEAR(e.z, z, 1e-11);
    const XyzEulerd eq = xyz_euler_from_quaternion(to_quaternion(XyzEulerd{x, y, z}));
    ASSERT_NEAR(eq.x, x, 1e-11);
    ASSERT_NEAR(eq.y, y, 1e-11);
    const XyzFixedd fq = xyz_fixed_from_quaternion(to_quaternion(XyzFixedd{x, y, z}));
    ASSERT_NEAR(fq.z, z, 1e-11);
    ASSERT_NEAR(fq.x, x, 1e-11);
  }
}

// Any rotation (random quaternion) survives matrix → angles → matrix; and our angles rebuild the
// same matrix as GLM's own extraction does (its angles may differ by the usual (x+π, π−y, z+π)).
TEST(CoreRotation, AngleRoundTripsOnArbitraryRotationsAgreeWithGlm) {
  RandomInputs in(23);
  for (int i = 0; i < 5000; ++i) {
    const Mat3d r = to_matrix3(in.unit_quaternion());
    ASSERT_LT(max_abs_diff(to_matrix3(xyz_fixed_from_matrix(r)), r), 1e-14);
    ASSERT_LT(max_abs_diff(to_matrix3(xyz_euler_from_matrix(r)), r), 1e-14);
    const XyzEulerd e = xyz_euler_from_matrix(r);
    ASSERT_LE(std::abs(e.y), pi / 2);
    ASSERT_LE(std::abs(e.x), pi);
    ASSERT_LE(std::abs(e.z), pi);
    double gx = 0, gy = 0, gz = 0;
    glm::extractEulerAngleXYZ(test::to_glm(Mat4d::from_linear(r)), gx, gy, gz);
    ASSERT_LT(max_abs_diff(to_matrix3(XyzEulerd{gx, gy, gz}), to_matrix3(e)), 1e-12);
  }
}

TEST(CoreRotation, GimbalLockPutsTheWholeTurnInX) {
  RandomInputs in(24);
  for (int i = 0; i < 2000; ++i) {
    const double x = in.uniform(-3, 3), z = in.uniform(-3, 3);
    for (double y : {pi / 2, -pi / 2}) {
      const Mat3d rf = to_matrix3(XyzFixedd{x, y, z});
      const XyzFixedd f = xyz_fixed_from_matrix(rf);
      ASSERT_EQ(f.z, 0.0);
      ASSERT_NEAR(f.y, y, 1e-7);  // y is determined only to sqrt(eps) at the lock
      ASSERT_LT(max_abs_diff(to_matrix3(f), rf), 1e-14);
      // Fixed at y = +90°: Rz(z)Ry(90°)Rx(x) = Ry(90°)Rx(x − z), so x − z is what survives.
      const double expected_x = std::remainder(y > 0 ? x - z : x + z, 2 * pi);
      ASSERT_NEAR(std::remainder(f.x - expected_x, 2 * pi), 0, 1e-12);
      const Mat3d re = to_matrix3(XyzEulerd{x, y, z});
      const XyzEulerd e = xyz_euler_from_matrix(re);
      ASSERT_EQ(e.z, 0.0);
      ASSERT_LT(max_abs_diff(to_matrix3(e), re), 1e-14);
    }
  }
}

// Just off the lock the naive formulas (x from r21/r22, z from r10/r00 separately) lose digits as
// 1/cos y; the extraction removes x exactly before reading z, so the matrix still round-trips.
TEST(CoreRotation, NearGimbalLockTheMatrixRoundTripsToRounding) {
  RandomInputs in(25);
  for (int i = 0; i < 2000; ++i) {
    const double x = in.uniform(-3, 3), z = in.uniform(-3, 3);
    for (double offset : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15}) {
      for (double y : {pi / 2 - offset, -pi / 2 + offset}) {
        const Mat3d r = to_matrix3(XyzFixedd{x, y, z});
        ASSERT_LT(max_abs_diff(to_matrix3(xyz_fixed_from_matrix(r)), r), 1e-14) << offset;
        const Mat3d re = to_matrix3(XyzEulerd{x, y, z});
        ASSERT_LT(max_abs_diff(to_matrix3(xyz_euler_from_matrix(re)), re), 1e-14) << offset;
      }
    }
  }
}

TEST(CoreRotation, IdentityConvertsToZeroEverywhere) {
  const Mat3d i = Mat3d::identity();
  const XyzFixedd f = xyz_fixed_from_matrix(i);
  EXPECT_EQ(f.x, 0.0);
  EXPECT_EQ(f.y, 0.0);
  EXPECT_EQ(f.z, 0.0);
  const XyzEulerd e = xyz_euler_from_matrix(i);
  EXPECT_EQ(e.x, 0.0);
  EXPECT_EQ(e.y, 0.0);
  EXPECT_EQ(e.z, 0.0);
  const AxisAngled a = axis_angle_from_matrix(i);
  EXPECT_EQ(a.angle, 0.0);
  EXPECT_EQ(a.axis, Vec3d(1, 0, 0));
  EXPECT_EQ(expmap_from_matrix(i).v, Vec3d{});
  EXPECT_EQ(to_matrix3(ExpMapd{}), i);
  EXPECT_EQ(to_quaternion(i), Quatd::identity());
  EXPECT_EQ(to_axis_angle(ExpMapd{}).angle, 0.0);
}

TEST(CoreRotation, AxisAngleAndExpmapMatchEigenOnRandomRotations) {
  RandomInputs in(26);
  for (int i = 0; i < 5000; ++i) {
    const Vec3d u = in.unit_vec3();
    const double angle = in.uniform(1e-3, pi - 1e-3);
    const Eigen::Matrix3d e = eigen_rotation(angle, to_eigen(u));
    const Mat3d r = to_matrix3(AxisAngled{u, angle});
    ASSERT_LT(max_abs_diff(r, e), 1e-15);
    const Eigen::AngleAxisd ea(e);
    const AxisAngled a = axis_angle_from_matrix(r);
    ASSERT_NEAR(a.angle, ea.angle(), 1e-13);
    ASSERT_NEAR(a.angle, angle, 1e-13);
    ASSERT_LT(max_abs_diff(a.axis, ea.axis()), 1e-11);
    const ExpMapd v = expmap_from_matrix(r);
    ASSERT_LT(max_abs_diff(v.v, u * angle), 1e-12);
    ASSERT_LT(max_abs_diff(to_matrix3(ExpMapd{u * angle}), e), 4e-15);
    ASSERT_LT(max_abs_diff(to_expmap(AxisAngled{u * 5.0, angle}).v, u * angle), 1e-15);
    const AxisAngled back = to_axis_angle(ExpMapd{u * angle});
    ASSERT_NEAR(back.angle, angle, 1e-15);
    ASSERT_LT(max_abs_diff(back.axis, u), 1e-15);
    ASSERT_LT(rotation_distance(to_quaternion(ExpMapd{u * angle}), test::from_eigen(Eigen::Quaterniond(ea))), 1e-15);
    ASSERT_LT(max_abs_diff(to_expmap(to_quaternion(ExpMapd{u * angle})).v, u * angle), 1e-13);
  }
}

// At 180° the matrix is symmetric, so the axis cannot come from its antisymmetric part; both ±u
// are right, and the angle must be π (never NaN, never a wrong axis).
TEST(CoreRotation, HalfTurnsKeepTheirAxis) {
  RandomInputs in(27);
  std::vector<Vec3d> axes = {
      {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, normalize(Vec3d(1, 1, 0)), normalize(Vec3d(1, -1, 1))};
  for (int i = 0; i < 2000; ++i) axes.push_back(in.unit_vec3());
  for (const Vec3d& u : axes) {
    for (double angle : {pi, pi - 1e-9, pi - 1e-6}) {
      const Mat3d r = to_matrix3(AxisAngled{u, angle});
      const AxisAngled a = axis_angle_from_matrix(r);
      ASSERT_NEAR(a.angle, angle, 1e-7);  // the angle is determined to sqrt(eps) at π
      ASSERT_LT(std::min(max_abs_diff(a.axis, u), max_abs_diff(a.axis, -u)), 1e-7);
      ASSERT_LT(max_abs_diff(to_matrix3(a), r), 1e-14);
      ASSERT_LT(max_abs_diff(to_matrix3(expmap_from_matrix(r)), r), 1e-14);
      ASSERT_LE(length(expmap_from_matrix(r).v), pi + 1e-12);
      ASSERT_LT(rotation_distance(to_quaternion(r), test::from_eigen(Eigen::Quaterniond(to_eigen(r)))), 1e-14);
      ASSERT_LT(max_abs_diff(to_matrix3(xyz_fixed_from_matrix(r)), r), 1e-14);
      ASSERT_LT(max_abs_diff(to_matrix3(xyz_euler_from_matrix(r)), r), 1e-14);
    }
  }
}

// Tiny exponential maps: the matrix must equal Rodrigues' series I + (1 − θ²/6)[v]× + (1/2 − θ²/24)[v]×²
// (exact to rounding for θ = |v| ≤ 1e-6), which a formula dividing by |v| would get wrong.
TEST(CoreRotation, TinyExponentialMapsAreAccurate) {
  RandomInputs in(28);
  for (int i = 0; i < 2000; ++i) {
    const Vec3d u = in.unit_vec3();
    for (double theta : {1e-6, 1e-9, 1e-12, 1e-200, 1e-300}) {
      const Vec3d v = u * theta;
      Eigen::Matrix3d k;
      k << 0, -v.z, v.y, v.z, 0, -v.x, -v.y, v.x, 0;
      const Eigen::Matrix3d series =
          Eigen::Matrix3d::Identity() + (1 - theta * theta / 6) * k + (0.5 - theta * theta / 24) * k * k;
      const Mat3d r = to_matrix3(ExpMapd{v});
      // Off the diagonal relative to θ: those terms are of size θ, far below any absolute tolerance.
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
          ASSERT_NEAR(r(row, col), series(row, col), row == col ? 3e-16 : theta * 1e-14);
      const Vec3d back = to_expmap(to_quaternion(ExpMapd{v})).v;
      ASSERT_LT(max_abs_diff(back, v), theta * 1e-12);
    }
  }
}

TEST(CoreRotation, ReparameterizedExpmapsDescribeTheSameRotationWithinPi) {
  RandomInputs in(29);
  for (int i = 0; i < 3000; ++i) {
    const Vec3d u = in.unit_vec3();
    const double theta = in.uniform(0, 20);
    const ExpMapd e{u * theta};
    const ExpMapd r = reparameterized(e);
    ASSERT_LE(length(r.v), pi + 1e-12);
    ASSERT_LT(max_abs_diff(to_matrix3(r), eigen_rotation(theta, to_eigen(u))), 1e-13);
    if (theta <= pi) {
      ASSERT_EQ(r.v, e.v);
    }
  }
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The labs store orientations in float: every conversion instantiates and round-trips there too,
// to float precision, with the same singular cases.
TEST(CoreRotation, FloatConversionsRoundTripToFloatPrecision) {
  test::RandomInputs in(30);
  auto max_diff = [](const Mat3f& a, const Mat3f& b) {
    float worst = 0;
    for (std::size_t i = 0; i < 9; ++i) worst = std::max(worst, std::abs(a.c[i] - b.c[i]));
    return worst;
  };
  for (int i = 0; i < 2000; ++i) {
    const Quatd qd = in.unit_quaternion();
    const Quatf q(float(qd.w), float(qd.x), float(qd.y), float(qd.z));
    const Mat3f r = to_matrix3(q);
    ASSERT_LT(max_diff(to_matrix3(xyz_fixed_from_matrix(r)), r), 4e-6f);
    ASSERT_LT(max_diff(to_matrix3(xyz_euler_from_matrix(r)), r), 4e-6f);
    ASSERT_LT(max_diff(to_matrix3(axis_angle_from_matrix(r)), r), 4e-6f);
    ASSERT_LT(max_diff(to_matrix3(expmap_from_matrix(r)), r), 4e-6f);
    ASSERT_LT(max_diff(to_matrix3(to_quaternion(xyz_euler_from_quaternion(q))), r), 4e-6f);
    ASSERT_LT(max_diff(to_matrix3(reparameterized(ExpMap<float>{to_expmap(q).v * -3.0f})),
                       to_matrix3(ExpMap<float>{to_expmap(q).v * -3.0f})),
              4e-5f);
  }
  const Mat3f lock = to_matrix3(XyzFixed<float>{0.3f, float(pi / 2), -0.2f});
  EXPECT_LT(max_diff(to_matrix3(xyz_fixed_from_matrix(lock)), lock), 4e-6f);
  EXPECT_EQ(to_matrix3(ExpMap<float>{}), Mat3f::identity());
}

}  // namespace
}  // namespace cglab
