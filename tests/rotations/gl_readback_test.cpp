// The rotations lab drawn headlessly with a real GL context: every helicopter's modelview read back
// from GL (glGetFloatv(GL_MODELVIEW_MATRIX), just before its geometry) equals the view times its
// independently composed modeling transform, for random input sequences; helicopters 2 and 4 agree
// in GL too; the read-back positions form the rectangle; and the KHR_debug groups named in
// docs/reference.md open in order. The view's matrix-stack trace (the panel's tree)
// agrees with GL at every node and with the independent composition at each helicopter.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "eigen_bridge.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/rotations/rotations_view.h"
#include "reference_rotations.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

namespace ref = rotations::reference;
using rotations::test_support::max_difference;
using rotations::test_support::to_eigen;

constexpr int kWidth = 160, kHeight = 120;

// GL keeps matrices in float; entries here reach ~30 (the view's translation).
constexpr double kFloatTolerance = 2e-5;

class RotationsGl : public ::testing::Test {
 protected:
  RotationsGl() : context_(kWidth, kHeight), lab_(test_lab_context()), view_(lab_) { view_.setup(); }
  ~RotationsGl() override { view_.teardown(); }
  void draw_after(const std::vector<ref::Step>& steps) {
    lab_.controls().invoke("reset");
    lab_.controls().invoke_all(ref::names(steps));
    glViewport(0, 0, kWidth, kHeight);
    view_.draw(kWidth, kHeight);
    glFinish();
  }
  gl::HeadlessContext context_;
  RotationsModel lab_;
  RotationsView view_;
};

TEST_F(RotationsGl, ReadBackModelviewsEqualIndependentlyComposedRotations) {
  for (unsigned seed = 1; seed <= 25; ++seed) {
    const auto steps = ref::random_steps(seed, static_cast<int>(seed * 3 % 41));
    draw_after(steps);
    const auto& rb = view_.readback();
    const Eigen::Matrix4d view = to_eigen(rb.view);
    EXPECT_LT(max_difference(view, to_eigen(lab_.view_matrix())), kFloatTolerance);
    const Eigen::Matrix3d expected[4] = {ref::euler(steps), ref::local(steps), ref::world(steps),
                                         ref::quaternion(steps)};
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Matrix4d want = view * ref::placed(to_eigen(lab_.fleet().position(i)), expected[i]);
      const Eigen::Matrix4d got = to_eigen(rb.modelviews[i]);
      EXPECT_LT(max_difference(got, want), kFloatTolerance)
          << lab_.fleet().orientation(i).scheme() << " after " << ref::names(steps) << "\nGL:\n"
          << got << "\nwant:\n"
          << want;
    }
  }
}

TEST_F(RotationsGl, LocalMatrixAndQuaternionHelicoptersTurnAlikeInGl) {
  for (unsigned seed = 50; seed < 60; ++seed) {
    draw_after(ref::random_steps(seed, 30));
    const auto& rb = view_.readback();
    // Same orientation: equal linear parts of the modelview (view·T·R has linear part Rv·R).
    EXPECT_LT(max_difference(to_eigen(rb.modelviews[1]).topLeftCorner<3, 3>(),
                             to_eigen(rb.modelviews[3]).topLeftCorner<3, 3>()),
              kFloatTolerance);
  }
  // …while the Euler helicopter parts company with them after +Y then +X.
  draw_after({{1, 1}, {0, 1}});
  EXPECT_GT(max_difference(to_eigen(view_.readback().modelviews[0]).topLeftCorner<3, 3>(),
                           to_eigen(view_.readback().modelviews[1]).topLeftCorner<3, 3>()),
            0.05);
}

TEST_F(RotationsGl, ReadBackPositionsFormARectangle) {
  draw_after(ref::random_steps(9, 17));
  const auto& rb = view_.readback();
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

TEST_F(RotationsGl, MatrixStackTraceAgreesWithGlAtEveryNode) {
  const auto steps = ref::random_steps(7, 11);
  draw_after(steps);
  const MatrixStackTrace& trace = view_.trace();
  EXPECT_TRUE(trace.balanced());
  int nodes = 0;
  for (const auto& step : trace.steps()) {
    if (step.kind != MatrixStackTrace::Step::Kind::Node) continue;
    ++nodes;
    ASSERT_TRUE(step.gl_modelview.has_value()) << step.text;
    EXPECT_LT(max_difference(to_eigen(step.modelview), to_eigen(*step.gl_modelview)), kFloatTolerance) << step.text;
  }
  EXPECT_GT(nodes, 5 * 4) << "the world axes, four helicopters and every part of each";
  // At each helicopter's node the trace holds view · placed(position, rotation), as composed by
  // the Eigen reference — not only what GL said.
  const Eigen::Matrix3d expected[4] = {ref::euler(steps), ref::local(steps), ref::world(steps), ref::quaternion(steps)};
  const char* names[4] = {"heli:euler", "heli:local-matrix", "heli:world-matrix", "heli:quaternion"};
  const Eigen::Matrix4d view = to_eigen(lab_.view_matrix());
  for (std::size_t i = 0; i < 4; ++i) {
    const int at = trace.find_node(names[i]);
    ASSERT_GE(at, 0) << names[i];
    const auto& step = trace.steps()[static_cast<std::size_t>(at)];
    EXPECT_EQ(step.depth, 2) << "one push below the view";
    EXPECT_LT(
        max_difference(to_eigen(step.modelview), view * ref::placed(to_eigen(lab_.fleet().position(i)), expected[i])),
        1e-9)
        << names[i];
  }
  // Each push opens a level the matching pop closes: depth goes back to 1 after each helicopter.
  int depth = 1;
  for (const auto& step : trace.steps()) {
    if (step.kind == MatrixStackTrace::Step::Kind::Push) {
      EXPECT_EQ(step.depth, ++depth);
    } else if (step.kind == MatrixStackTrace::Step::Kind::Pop) {
      EXPECT_EQ(step.depth, --depth);
    }
  }
  EXPECT_EQ(depth, 1);
}

TEST(MatrixStackTrace, ComposesLikeGlAndRecordsUnderflow) {
  MatrixStackTrace trace;
  const Mat4d a = translation(Vec3d{1, 2, 3}), b = rotation_y(0.3), c = rotation_x(-1.1);
  trace.load("load", a);
  trace.push();
  trace.transform("b", b);
  trace.transform("c", c);
  trace.node("inner");
  trace.pop();
  trace.node("outer");
  EXPECT_TRUE(trace.balanced());
  // Calls multiply onto the right: the inner node sees a·b·c, in Eigen as in GL's definition.
  const Eigen::Matrix4d want = to_eigen(a) * to_eigen(b) * to_eigen(c);
  EXPECT_LT(max_difference(to_eigen(trace.steps()[static_cast<std::size_t>(trace.find_node("inner"))].modelview), want),
            1e-15);
  EXPECT_EQ(trace.steps()[static_cast<std::size_t>(trace.find_node("outer"))].modelview, a);
  trace.pop();
  EXPECT_FALSE(trace.balanced()) << "a pop with only the bottom matrix left is GL's underflow";
  EXPECT_EQ(trace.top(), a);
}

std::vector<std::string> g_groups;
void GLAPIENTRY record_group(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message, const void*) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP)
    g_groups.emplace_back(message, length >= 0 ? static_cast<std::size_t>(length) : std::string(message).size());
}

TEST_F(RotationsGl, DebugGroupsNameEachHelicopterInOrder) {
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
  EXPECT_EQ(helicopters,
            (std::vector<std::string>{"heli:euler", "heli:local-matrix", "heli:world-matrix", "heli:quaternion"}));
}

}  // namespace
}  // namespace cglab
