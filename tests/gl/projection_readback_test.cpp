// core/math's frustum() and look_at() against the matrices Mesa itself builds for glFrustum and
// gluLookAt, read back with glGetFloatv from a headless compatibility context (tests).
// Mesa keeps matrices in float, so the comparison is to float precision relative to each entry.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "gl/gl.h"  // first: it defines GL_GLEXT_PROTOTYPES before any GL header is read
#include "gl/headless_context.h"

#include <GL/glu.h>

namespace cglab {
namespace {

void expect_float_equal(const Mat4d& gl_matrix, const Mat4d& ours, const char* what, int i) {
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      ASSERT_NEAR(gl_matrix(r, k), ours(r, k), 4e-7 * std::max(1.0, std::abs(ours(r, k))))
          << what << " case " << i << " at " << r << "," << k;
}

TEST(CoreGlProjection, FrustumAndLookAtEqualMesasGlFrustumAndGluLookAt) {
  gl::HeadlessContext context(16, 16);
  context.make_current();
  Rng rng(5);
  for (int i = 0; i < 300; ++i) {
    const double l = rng.uniform(-3, -0.1), r = rng.uniform(0.1, 3), b = rng.uniform(-3, -0.1), t = rng.uniform(0.1, 3);
    const double n = rng.uniform(0.05, 2), f = n + rng.uniform(1, 500);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(l, r, b, t, n, f);
    expect_float_equal(gl::current_projection(), frustum(l, r, b, t, n, f), "glFrustum", i);

    const Vec3d eye(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    const Vec3d center(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    const Vec3d up(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (length(cross(normalize(center - eye), normalize(up))) < 0.2) continue;  // up (nearly) along the view: undefined
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(eye.x, eye.y, eye.z, center.x, center.y, center.z, up.x, up.y, up.z);
    // Mesa's gluLookAt computes in float, so its translation column carries float error times |eye|.
    const Mat4d gl_view = gl::current_modelview();
    const Mat4d ours = look_at(eye, center, up);
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k)
        ASSERT_NEAR(gl_view(row, k), ours(row, k), (k == 3 ? 4e-6 * length(eye) : 0) + 2e-6)
            << "gluLookAt case " << i << " at " << row << "," << k;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace cglab
