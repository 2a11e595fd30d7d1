// Vectors and matrices of core/math against Eigen and GLM: products, determinant, general and
// rigid inverse, glFrustum / gluLookAt equality (GLM's frustum and lookAt follow the GL manuals),
// the planar shadow matrix against a direct ray–plane intersection, and vector edge cases.
#include <glm/gtc/matrix_transform.hpp>

#include "core/math/mat.h"
#include "math_oracle.h"

namespace cglab {
namespace {

using test::max_abs_diff;
using test::RandomInputs;
using test::to_eigen;

TEST(CoreVec, DotCrossLengthFollowTheirDefinitions) {
  const Vec3d a{1, 2, 3}, b{-4, 5, 0.5};
  EXPECT_DOUBLE_EQ(dot(a, b), -4 + 10 + 1.5);
  EXPECT_EQ(cross(a, b), Vec3d(2 * 0.5 - 3 * 5, 3 * -4 - 1 * 0.5, 1 * 5 - 2 * -4));
  EXPECT_DOUBLE_EQ(length(Vec3d(2, 3, 6)), 7);
  EXPECT_DOUBLE_EQ(cross(Vec2d(1, 0), Vec2d(0, 1)), 1);
  EXPECT_EQ(lerp(Vec3d(0, 0, 0), Vec3d(2, 4, 8), 0.25), Vec3d(0.5, 1, 2));
}

TEST(CoreVec, NormalizeOfZeroAndNonfiniteIsZero) {
  EXPECT_EQ(normalize(Vec3d{}), Vec3d{});
  EXPECT_EQ(normalize(Vec3d(std::numeric_limits<double>::infinity(), 0, 0)), Vec3d{});
  EXPECT_EQ(normalize(Vec3d(std::nan(""), 1, 0)), Vec3d{});
}

// sqrt(v·v) underflows to 0 below ~1e-154 and overflows above ~1e154; the rescaled path must not.
TEST(CoreVec, LengthAndNormalizeSurviveExtremeMagnitudes) {
  EXPECT_DOUBLE_EQ(length(Vec3d(3e-200, 4e-200, 0)), 5e-200);
  EXPECT_DOUBLE_EQ(length(Vec3d(3e200, 0, 4e200)), 5e200);
  for (double s : {1e-320, 1e-300, 1e-170, 1.0, 1e170, 1e300}) {
    const Vec3d u = normalize(Vec3d(1, -2, 2) * s);
    EXPECT_NEAR(u.x, 1.0 / 3, 1e-15) << s;
    EXPECT_NEAR(u.y, -2.0 / 3, 1e-15) << s;
    EXPECT_NEAR(length(u), 1, 1e-15) << s;
  }
}

TEST(CoreMat, ProductsMatchEigenOnRandomInputs) {
  RandomInputs in(11);
  for (int i = 0; i < 3000; ++i) {
    const Mat4d a = in.mat4(), b = in.mat4();
    const Vec4d v = in.vec4(-10, 10);
    ASSERT_LT(max_abs_diff(a * b, to_eigen(a) * to_eigen(b)), 1e-12);
    const Eigen::Vector4d ev = to_eigen(a) * to_eigen(v);
    const Vec4d av = a * v;
    for (int r = 0; r < 4; ++r) ASSERT_NEAR(av[static_cast<std::size_t>(r)], ev(r), 1e-12);
    const Mat3d c = in.mat3(), d = in.mat3();
    ASSERT_LT(max_abs_diff(c * d, to_eigen(c) * to_eigen(d)), 1e-12);
    ASSERT_EQ(max_abs_diff(transpose(a), to_eigen(a).transpose()), 0.0);
  }
}

TEST(CoreMat, ColumnMajorStorageIsWhatGlExpects) {
  const Mat4d t = translation(Vec3d(5, 6, 7));
  EXPECT_EQ(t.data()[12], 5);  // glLoadMatrix reads the translation from elements 12, 13, 14
  EXPECT_EQ(t.data()[13], 6);
  EXPECT_EQ(t.data()[14], 7);
  EXPECT_EQ(transform_point(t, Vec3d(1, 1, 1)), Vec3d(6, 7, 8));
  EXPECT_EQ(transform_direction(t, Vec3d(1, 1, 1)), Vec3d(1, 1, 1));
}

// Relative error of the inverse: our A⁻¹ against Eigen's (partial-pivot LU), scaled by ‖A⁻¹‖.
double relative_inverse_error(const Mat4d& ours, const Eigen::Matrix4d& theirs) {
  return max_abs_diff(ours, theirs) / theirs.cwiseAbs().maxCoeff();
}

TEST(CoreMat, DeterminantAndInverseMatchEigenOnRandomMatrices) {
  RandomInputs in(12);
  for (int i = 0; i < 5000; ++i) {
    const Mat4d a = in.mat4();
    const Eigen::Matrix4d e = to_eigen(a);
    ASSERT_NEAR(determinant(a), e.determinant(), 1e-9 * std::max(1.0, std::abs(e.determinant())));
    bool ok = false;
    const Mat4d inv = inverse(a, &ok);
    ASSERT_TRUE(ok);
    const double condition = e.norm() * e.inverse().norm();
    ASSERT_LT(relative_inverse_error(inv, e.inverse()), 1e-15 * condition + 1e-13) << i;

    const Mat3d b = in.mat3();
    const Eigen::Matrix3d eb = to_eigen(b);
    ASSERT_NEAR(determinant(b), eb.determinant(), 1e-10 * std::max(1.0, std::abs(eb.determinant())));
    const Mat3d binv = inverse(b, &ok);
    ASSERT_TRUE(ok);
    ASSERT_LT(max_abs_diff(binv, eb.inverse()) / eb.inverse().cwiseAbs().maxCoeff(),
              1e-15 * eb.norm() * eb.inverse().norm() + 1e-13);
  }
}

// Every single-entry position of the 4×4 cofactor formula matters: a matrix that is the identity
// except for one entry exercises each of the 16 output formulas against the exact answer.
TEST(CoreMat, InverseIsExactOnElementaryMatrices) {
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      Mat4d a = Mat4d::identity();
      a(r, k) = r == k ? 4.0 : 3.0;
      Mat4d expected = Mat4d::identity();
      expected(r, k) = r == k ? 0.25 : -3.0;
      bool ok = false;
      EXPECT_EQ(inverse(a, &ok), expected) << r << "," << k;
      EXPECT_TRUE(ok);
    }
}

TEST(CoreMat, InverseAcceptsStrongScalingAndRefusesSingularMatrices) {
  // Scale-independent test: diag(1e6, 1, 1, 1e-6) is perfectly conditioned column by column.
  bool ok = false;
  const Mat4d d = scale(Vec3d(1e6, 1, 1e-6));
  const Mat4d dinv = inverse(d, &ok);
  EXPECT_TRUE(ok);
  EXPECT_LT(max_abs_diff(dinv, to_eigen(d).inverse()), 1e-20 * 1e6);
  EXPECT_DOUBLE_EQ(dinv(0, 0), 1e-6);
  EXPECT_DOUBLE_EQ(dinv(2, 2), 1e6);

  RandomInputs in(13);
  for (int i = 0; i < 1000; ++i) {
    // Rank 3: the last column a combination of the others (Eigen's LU agrees it is singular).
    Mat4d a = in.mat4();
    a.set_column(3, a.column(0) * in.uniform(-2, 2) + a.column(1) * in.uniform(-2, 2));
    Eigen::FullPivLU<Eigen::Matrix4d> lu(to_eigen(a));
    ASSERT_EQ(lu.rank(), 3);
    ok = true;
    EXPECT_EQ(inverse(a, &ok), Mat4d::identity());
    ASSERT_FALSE(ok);
    Mat3d b = in.mat3();
    b.set_column(2, b.column(0) * in.uniform(-2, 2) - b.column(1) * in.uniform(-2, 2));
    ok = true;
    EXPECT_EQ(inverse(b, &ok), Mat3d::identity());
    ASSERT_FALSE(ok);
  }
  Mat4d zero;
  EXPECT_EQ(inverse(zero, &ok), Mat4d::identity());
  EXPECT_FALSE(ok);
  Mat4d nan_matrix = Mat4d::identity();
  nan_matrix(1, 2) = std::nan("");
  inverse(nan_matrix, &ok);
  EXPECT_FALSE(ok);
}

TEST(CoreMat, RigidInverseEqualsGeneralInverseForRigidTransforms) {
  RandomInputs in(14);
  for (int i = 0; i < 2000; ++i) {
    const Mat4d m = translation(in.vec3(-50, 50)) * rotation_axis_angle(in.unit_vec3(), in.uniform(-4, 4));
    ASSERT_LT(max_abs_diff(rigid_inverse(m), to_eigen(m).inverse()), 1e-12);
  }
}

TEST(CoreMat, AxisRotationsMatchEigenAngleAxis) {
  RandomInputs in(15);
  for (int i = 0; i < 2000; ++i) {
    const double a = in.uniform(-7, 7);
    const Vec3d u = in.unit_vec3();
    ASSERT_LT(max_abs_diff(rotation3_x(a), Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix()), 1e-15);
    ASSERT_LT(max_abs_diff(rotation3_y(a), Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix()), 1e-15);
    ASSERT_LT(max_abs_diff(rotation3_z(a), Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix()), 1e-15);
    ASSERT_LT(max_abs_diff(rotation3_axis_angle(u * 3.0, a), Eigen::AngleAxisd(a, to_eigen(u)).toRotationMatrix()),
              1e-15);
  }
  // Counter-clockwise looking down the axis toward the origin: +90° about z takes x to y.
  EXPECT_LT(max_abs_diff(transform_point(rotation_z(radians(90.0)), Vec3d(1, 0, 0)), Vec3d(0, 1, 0)), 1e-16);
  EXPECT_EQ(rotation3_axis_angle(Vec3d{}, 1.0), Mat3d::identity());
}

TEST(CoreMat, FrustumAndLookAtMatchGlm) {
  RandomInputs in(16);
  for (int i = 0; i < 2000; ++i) {
    const double l = in.uniform(-3, -0.1), r = in.uniform(0.1, 3), b = in.uniform(-3, -0.1), t = in.uniform(0.1, 3);
    const double n = in.uniform(0.01, 2), f = n + in.uniform(0.5, 1000);
    ASSERT_LT(max_abs_diff(frustum(l, r, b, t, n, f), test::from_glm(glm::frustum(l, r, b, t, n, f))), 1e-12);
    const Vec3d eye = in.vec3(-20, 20), center = in.vec3(-20, 20), up = in.unit_vec3();
    if (length(cross(normalize(center - eye), up)) < 1e-3) continue;  // gluLookAt needs up not along the view
    const glm::dmat4 g = glm::lookAt(glm::dvec3(eye.x, eye.y, eye.z), glm::dvec3(center.x, center.y, center.z),
                                     glm::dvec3(up.x, up.y, up.z));
    ASSERT_LT(max_abs_diff(look_at(eye, center, up), test::from_glm(g)), 1e-12);
  }
}

TEST(CoreMat, PerspectiveOrthoAndNormalMatrixMatchGlmAndTheirDefinition) {
  RandomInputs in(18);
  for (int i = 0; i < 2000; ++i) {
    const double fovy = in.uniform(0.1, 3), aspect = in.uniform(0.2, 5), n = in.uniform(0.01, 2),
                 f = n + in.uniform(0.5, 100);
    ASSERT_LT(max_abs_diff(perspective(fovy, aspect, n, f), test::from_glm(glm::perspective(fovy, aspect, n, f))),
              1e-12);
    const double l = in.uniform(-9, -1), r = in.uniform(1, 9), b = in.uniform(-9, -1), t = in.uniform(1, 9);
    ASSERT_LT(max_abs_diff(ortho(l, r, b, t, -n, f), test::from_glm(glm::ortho(l, r, b, t, -n, f))), 1e-12);
    // A normal stays perpendicular to every tangent after any invertible transform.
    const Mat4d m = in.mat4();
    const Vec3d tangent = in.vec3(), normal = normalize(cross(tangent, in.vec3()));
    const Vec3d moved_tangent = transform_direction(m, tangent), moved_normal = normal_matrix(m) * normal;
    ASSERT_NEAR(dot(moved_tangent, moved_normal), 0, 1e-9 * length(moved_tangent) * length(moved_normal));
  }
}

// The shadow matrix, checked point by point against intersecting the line light→p with the plane.
TEST(CoreMat, PlanarShadowLandsWhereTheLightRayMeetsThePlane) {
  RandomInputs in(17);
  for (int i = 0; i < 2000; ++i) {
    const Vec3d n = in.unit_vec3();
    const double d = in.uniform(-3, 3);
    const Vec3d light = n * (d + in.uniform(5, 10)) + in.vec3();    // on the positive side of the plane
    const Vec3d p = n * (d + in.uniform(0.1, 4)) + in.vec3(-3, 3);  // between plane and light (mostly)
    const Vec3d dir = p - light;
    if (std::abs(dot(n, dir)) < 1e-3) continue;
    const double t = (d - dot(n, light)) / dot(n, dir);
    const Vec3d expected = light + dir * t;
    const Vec4d h = planar_shadow(light, n, d) * Vec4d(p, 1.0);
    ASSERT_LT(max_abs_diff(h.xyz() / h.w, expected), 1e-9 * std::max(1.0, max_abs_component(expected)));
    ASSERT_NEAR(dot(n, h.xyz() / h.w), d, 1e-9 * std::max(1.0, max_abs_component(expected)));
  }
}

}  // namespace
}  // namespace cglab
