// The rotations lab drawn headlessly with a real GL context: every helicopter's modelview read back
// from GL (glGetFloatv(GL_MODELVIEW_MATRIX), just before its geometry) equals the view times its
// independently composed modeling transform, for random input sequences; helicopters 2 and 4 agree
// in GL too; the read-back positions form the rectangle; and the KHR_debug groups named in
// CONTRACTS.md open in order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "eigen_bridge.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/rotations/rotations_lab.h"
#include "reference_rotations.h"

namespace cglab {
namespace {

namespace ref = rotations::reference;
using rotations::test_support::max_difference;
using rotations::test_support::to_eigen;

constexpr int kWidth = 160, kHeight = 120;

// GL keeps matrices in float; entries here reach ~30 (the view's translation).
constexpr double kFloatTolerance = 2e-5;

class rotations_gl : public ::testing::Test {
 protected:
  rotations_gl() : context_(kWidth, kHeight) { lab_.setup(); }
  ~rotations_gl() override { lab_.teardown(); }
  void draw_after(const std::vector<ref::Step>& steps) {
    lab_.controls().invoke("reset");
    lab_.controls().invoke_all(ref::names(steps));
    glViewport(0, 0, kWidth, kHeight);
    lab_.draw(kWidth, kHeight);
    glFinish();
  }
  gl::HeadlessContext context_;
  RotationsLab lab_;
};

TEST_F(rotations_gl, ReadBackModelviewsEqualIndependentlyComposedRotations) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const auto steps = ref::random_steps(seed, static_cast<int>(seed * 3 % 41));
    draw_after(steps);
    const auto& rb = lab_.readback();
    const Eigen::Matrix4d view = to_eigen(rb.view);
    EXPECT_LT(max_difference(view, to_eigen(lab_.view_matrix())), kFloatTolerance);
    const Eigen::Matrix3d expected[4] = {ref::euler(steps), ref::local(steps), ref::world(steps), ref::quaternion(steps)};
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Matrix4d want = view * ref::placed(to_eigen(lab_.fleet().position(i)), expected[i]);
      const Eigen::Matrix4d got = to_eigen(rb.modelviews[i]);
      EXPECT_LT(max_difference(got, want), kFloatTolerance)
          << lab_.fleet().orientation(i).scheme() << " after " << ref::names(steps) << "\nGL:\n" << got << "\nwant:\n" << want;
    }
  }
}

TEST_F(rotations_gl, LocalMatrixAndQuaternionHelicoptersTurnAlikeInGl) {
  for (unsigned seed = 50; seed < 60; ++seed) {
    draw_after(ref::random_steps(seed, 30));
    const auto& rb = lab_.readback();
    // Same orientation: equal linear parts of the modelview (view·T·R has linear part Rv·R).
    EXPECT_LT(max_difference(to_eigen(rb.modelviews[1]).topLeftCorner<3, 3>(), to_eigen(rb.modelviews[3]).topLeftCorner<3, 3>()),
              kFloatTolerance);
  }
  // …while the Euler helicopter parts company with them after +Y then +X.
  draw_after({{1, 1}, {0, 1}});
  EXPECT_GT(max_difference(to_eigen(lab_.readback().modelviews[0]).topLeftCorner<3, 3>(),
                           to_eigen(lab_.readback().modelviews[1]).topLeftCorner<3, 3>()),
            0.05);
}

TEST_F(rotations_gl, ReadBackPositionsFormARectangle) {
  draw_after(ref::random_steps(9, 17));
  const auto& rb = lab_.readback();
  const Eigen::Matrix4d view_inverse = to_eigen(rb.view).inverse();
  Eigen::Vector3d p[4];
  for (std::size_t i = 0; i < 4; ++i) p[i] = (view_inverse * to_eigen(rb.modelviews[i])).topRightCorner<3, 1>();
  EXPECT_LT(p[0].norm(), 1e-4) << "helicopter 1 at the world origin";
  EXPECT_GT(p[1].x(), 1.0);
  EXPECT_LT(Eigen::Vector2d(p[1].y(), p[1].z()).norm(), 1e-4) << "helicopter 2 on the X axis";
  EXPECT_LT(std::abs(p[2].x()), 1e-4) << "helicopter 3 on another axis";
  EXPECT_LT(std::abs((p[1] - p[0]).dot(p[2] - p[0])), 1e-3) << "right angle at helicopter 1";
  EXPECT_LT((p[3] - (p[1] + p[2] - p[0])).norm(), 1e-4) << "helicopter 4 completes the rectangle";
}

std::vector<std::string> g_groups;
void GLAPIENTRY record_group(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message, const void*) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP) g_groups.emplace_back(message, length >= 0 ? static_cast<std::size_t>(length) : std::string(message).size());
}

TEST_F(rotations_gl, DebugGroupsNameEachHelicopterInOrder) {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(record_group, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  g_groups.clear();
  draw_after({{0, 1}, {1, -1}});
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  std::vector<std::string> helicopters;
  for (const auto& g : g_groups)
    if (g.rfind("heli:", 0) == 0) helicopters.push_back(g);
  EXPECT_EQ(helicopters, (std::vector<std::string>{"heli:euler", "heli:local-matrix", "heli:world-matrix", "heli:quaternion"}));
}

}  // namespace
}  // namespace cglab
