// Headless rendering: an EGL surfaceless context draws, and read-back pixels are what GL's rules
// predict (clear color, a flat-shaded quad covering known pixels, depth and stencil present).
#include "gl/headless_context.h"

#include <gtest/gtest.h>

#include "gl/gl.h"

namespace cglab {
namespace {

TEST(GlHeadless, ClearsAndDrawsKnownPixels) {
  gl::HeadlessContext context(64, 32);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 32, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3ub(255, 0, 0);
  glBegin(GL_QUADS);  // covers pixel centers x in [10, 20), y in [4, 8)
  glVertex2f(10, 4);
  glVertex2f(20, 4);
  glVertex2f(20, 8);
  glVertex2f(10, 8);
  glEnd();
  glFinish();
  const Image img = gl::read_pixels(64, 32);  // row 0 at the top
  auto pixel = [&](int x, int y_from_bottom) { return img.at(x, 31 - y_from_bottom); };
  EXPECT_EQ(pixel(10, 4)[0], 255);
  EXPECT_EQ(pixel(19, 7)[0], 255);
  EXPECT_EQ(pixel(20, 4)[0], 0);
  EXPECT_EQ(pixel(9, 4)[2], 255);
  EXPECT_EQ(pixel(10, 8)[2], 255);
  EXPECT_EQ(pixel(0, 0)[2], 255);
  GLint depth_bits = 0, stencil_bits = 0;
  glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
  glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
  EXPECT_GE(depth_bits, 24);
  EXPECT_GE(stencil_bits, 8);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlHeadless, ModelviewReadBackMatchesOurMatrices) {
  gl::HeadlessContext context(8, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);
  const Mat4d expected = translation(Vec3d(1, 2, 3)) * rotation_z(radians(90.0));
  const Mat4d got = gl::current_modelview();
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got(r, k), expected(r, k), 1e-6) << r << "," << k;
  gl::load_matrix(expected);
  EXPECT_NEAR(gl::current_modelview()(0, 3), 1.0, 1e-7);
}

TEST(GlHeadless, DebugGroupsNestWithoutErrors) {
  gl::HeadlessContext context(8, 8);
  {
    gl::DebugGroup outer("world");
    gl::DebugGroup inner(std::string("heli0/rotor"));
  }
  GLint depth = -1;
  glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);  // back to the default group
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace cglab
