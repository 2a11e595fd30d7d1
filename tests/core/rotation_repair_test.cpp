// Drift measures and repairs of core/math/rotation_repair.h: the nearest rotation is checked against
// Eigen's SVD (U·Vᵀ is the orthogonal polar factor), and a long chain of incremental rotations in
// float — the situation of Assignment 2's hint — is measured before and after repair.
#include "core/math/rotation_repair.h"
#include "math_oracle.h"

namespace cglab {
namespace {

using test::max_abs_diff;
using test::RandomInputs;
using test::to_eigen;

Eigen::Matrix3d svd_polar_factor(const Mat3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(to_eigen(m), Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

TEST(CoreRotationRepair, OrthonormalityErrorMatchesItsDefinition) {
  RandomInputs in(41);
  for (int i = 0; i < 2000; ++i) {
    const Mat3d m = in.mat3(-2, 2);
    const Eigen::Matrix3d e = to_eigen(m);
    ASSERT_NEAR(orthonormality_error(m), (e.transpose() * e - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                1e-13);
    ASSERT_LT(orthonormality_error(rotation3_axis_angle(in.unit_vec3(), in.uniform(-4, 4))), 4e-15);
  }
  Mat4d m = rotation_x(0.3);
  EXPECT_LT(orthonormality_error(m), 1e-15);
  m(3, 0) = 0.25;
  EXPECT_DOUBLE_EQ(orthonormality_error(m), 0.25);
  EXPECT_DOUBLE_EQ(unit_error(Quatd(2, 0, 0, 0)), 1);
  EXPECT_DOUBLE_EQ(unit_error(Quatd(0.6, 0, 0.8, 0)), 0);
}

TEST(CoreRotationRepair, NearestRotationIsTheSvdPolarFactor) {
  RandomInputs in(42);
  for (double noise : {1e-9, 1e-5, 1e-2, 0.3}) {
    for (int i = 0; i < 1000; ++i) {
      Mat3d m = rotation3_axis_angle(in.unit_vec3(), in.uniform(-4, 4));
      for (auto& x : m.c) x += in.uniform(-noise, noise);
      const Mat3d r = nearest_rotation(m);
      ASSERT_LT(max_abs_diff(r, svd_polar_factor(m)), 1e-13) << noise;
      ASSERT_LT(orthonormality_error(r), 1e-15);
      ASSERT_NEAR(determinant(r), 1, 1e-15);
    }
  }
}

TEST(CoreRotationRepair, GramSchmidtKeepsXAndMakesAProperRotation) {
  RandomInputs in(43);
  for (int i = 0; i < 2000; ++i) {
    const Mat3d m = in.mat3(-3, 3);
    const Mat3d r = gram_schmidt_orthonormalized(m);
    ASSERT_LT(orthonormality_error(r), 4e-15);
    ASSERT_NEAR(determinant(r), 1, 4e-15);
    ASSERT_LT(max_abs_diff(r.column(0), normalize(m.column(0))), 1e-15);
    // y stays in the plane of the first two columns, on the same side as the original y.
    ASSERT_NEAR(dot(r.column(1), cross(m.column(0), m.column(1))), 0, 1e-12);
    ASSERT_GT(dot(r.column(1), m.column(1)), 0);
  }
  EXPECT_EQ(gram_schmidt_orthonormalized(Mat3d{}), Mat3d::identity());
  // A reflection is not near any rotation: nearest_rotation falls back to Gram–Schmidt.
  const Mat3d mirror = Mat3d::from_rows({1, 0, 0}, {0, 1, 0}, {0, 0, -1});
  EXPECT_NEAR(determinant(nearest_rotation(mirror)), 1, 1e-15);
}

// 100 000 small rotations accumulated in float drift visibly; one repair brings the matrix back to
// float rounding, keeps the translation, and stays close to the exact (double) orientation.
TEST(CoreRotationRepair, AccumulatedFloatDriftIsMeasuredAndRepaired) {
  const Mat4f step = rotation_axis_angle(Vec3f(0.3f, 1, 0.2f), 0.01f);
  Mat4f pose = translation(Vec3f(1, 2, 3));
  Quatf q = Quatf::identity();
  const Quatf q_step = Quatf::from_axis_angle({0.3f, 1, 0.2f}, 0.01f);
  for (int i = 0; i < 100000; ++i) {
    pose = pose * step;
    q = q * q_step;
  }
  EXPECT_GT(orthonormality_error(pose), 1e-5f);
  EXPECT_GT(unit_error(q), 1e-5f);
  const Mat4f repaired = reorthonormalized(pose);
  EXPECT_LT(orthonormality_error(repaired), 1e-6f);
  EXPECT_EQ(repaired.translation(), Vec3f(1, 2, 3));
  EXPECT_LT(unit_error(renormalized(q)), 1e-6f);
  const Mat4d exact = rotation_axis_angle(Vec3d(0.3, 1, 0.2), 100000 * 0.01);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(repaired(r, k), exact(r, k), 2e-2);
}

}  // namespace
}  // namespace cglab
