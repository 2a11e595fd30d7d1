// See gl_self_test.h. The canvas is 64×64 with glOrtho(0, 64, 0, 64, -1, 1): a vertex at (x, y)
// lands on pixel (x, y), and eye depth z on window depth (1 − z) / 2.
#include "web/gl_self_test.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab::web {

namespace {

constexpr int kSide = 64;

struct Checks {
  int failed = 0;
  void check(const std::string& name, bool ok, const std::string& detail = "") {
    if (!ok) ++failed;
    std::printf("%s %s%s%s\n", ok ? "PASS" : "FAIL", name.c_str(), ok || detail.empty() ? "" : ": ",
                ok ? "" : detail.c_str());
  }
};

struct Rgb {
  int r, g, b;
};
Rgb pixel(int x, int y) {
  unsigned char p[4] = {};
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  return {p[0], p[1], p[2]};
}
bool near(const Rgb& a, const Rgb& b) {
  return std::abs(a.r - b.r) <= 2 && std::abs(a.g - b.g) <= 2 && std::abs(a.b - b.b) <= 2;
}
std::string text(const Rgb& c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}
void expect_pixel(Checks& checks, const std::string& name, int x, int y, const Rgb& expected) {
  const Rgb got = pixel(x, y);
  checks.check(
      name, near(got, expected),
      "pixel " + std::to_string(x) + "," + std::to_string(y) + " is " + text(got) + ", expected " + text(expected));
}

void clear() {
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kSide, 0, kSide, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void square(float x, float y, float side) {
  glBegin(GL_QUADS);
  glVertex2f(x, y), glVertex2f(x + side, y), glVertex2f(x + side, y + side), glVertex2f(x, y + side);
  glEnd();
}

void display_lists(Checks& checks) {
  clear();
  glColor3f(0, 1, 0);
  const GLuint list = glGenLists(3);
  glNewList(list, GL_COMPILE);
  glColor3f(1, 0, 0);
  glTranslatef(32, 0, 0);
  square(0, 0, 16);
  glEndList();
  // GL_COMPILE runs nothing: no pixel drawn, the colour and the matrix as they were.
  expect_pixel(checks, "display list: compiling draws nothing", 40, 8, {0, 0, 0});
  GLfloat color[4] = {}, modelview[16] = {};
  glGetFloatv(GL_CURRENT_COLOR, color);
  glGetFloatv(GL_MODELVIEW_MATRIX, modelview);
  checks.check(
      "display list: compiling leaves the current colour", color[0] == 0 && color[1] == 1 && color[2] == 0,
      "current colour " + std::to_string(color[0]) + "," + std::to_string(color[1]) + "," + std::to_string(color[2]));
  checks.check("display list: compiling leaves the modelview matrix", modelview[12] == 0,
               "translation x " + std::to_string(modelview[12]));
  // glCallList runs the recorded glColor and glTranslate, then the square.
  glCallList(list);
  expect_pixel(checks, "display list: the list's glColor and glTranslate run at glCallList", 40, 8, {255, 0, 0});
  expect_pixel(checks, "display list: nothing at the untranslated place", 8, 8, {0, 0, 0});
  glGetFloatv(GL_MODELVIEW_MATRIX, modelview);
  glGetFloatv(GL_CURRENT_COLOR, color);
  checks.check("display list: glCallList leaves the list's translation", modelview[12] == 32,
               "translation x " + std::to_string(modelview[12]));
  checks.check("display list: glCallList leaves the list's colour", color[0] == 1 && color[1] == 0,
               "current colour " + std::to_string(color[0]) + "," + std::to_string(color[1]));
  // A list of state alone: glEnable and a colour, run at glCallList.
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glNewList(list + 1, GL_COMPILE);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0, 0, 1);
  glEndList();
  checks.check("display list: glEnable inside is not run while compiling", glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
  glCallList(list + 1);
  checks.check("display list: glEnable inside runs at glCallList", glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  square(0, 32, 16);
  expect_pixel(checks, "display list: its colour is current after glCallList", 8, 40, {0, 0, 255});
  // GL_COMPILE_AND_EXECUTE runs as it records.
  glColor3f(1, 1, 1);
  glNewList(list + 2, GL_COMPILE_AND_EXECUTE);
  glColor3f(1, 1, 0);
  glEndList();
  glGetFloatv(GL_CURRENT_COLOR, color);
  checks.check("display list: GL_COMPILE_AND_EXECUTE runs the calls at once",
               color[0] == 1 && color[1] == 1 && color[2] == 0);
  glDeleteLists(list, 3);
}

// One primitive, each vertex with its own colour.
struct Corner {
  float r, g, b, x, y;
};
void primitive(GLenum mode, std::initializer_list<Corner> corners) {
  glBegin(mode);
  for (const Corner& c : corners) glColor3f(c.r, c.g, c.b), glVertex2f(c.x, c.y);
  glEnd();
}

void flat_shading(Checks& checks) {
  clear();
  glShadeModel(GL_FLAT);
  // A triangle: the third vertex's colour everywhere.
  primitive(GL_TRIANGLES, {{1, 0, 0, 0, 0}, {0, 1, 0, 30, 0}, {0, 0, 1, 0, 30}});
  expect_pixel(checks, "GL_FLAT triangle: the third vertex's colour (at a corner)", 2, 2, {0, 0, 255});
  expect_pixel(checks, "GL_FLAT triangle: the third vertex's colour (near the second)", 26, 2, {0, 0, 255});
  // A quad: its fourth vertex's colour.
  primitive(GL_QUADS, {{1, 0, 0, 34, 0}, {0, 1, 0, 62, 0}, {0, 0, 1, 62, 28}, {1, 1, 0, 34, 28}});
  expect_pixel(checks, "GL_FLAT quad: the fourth vertex's colour (near the first)", 36, 2, {255, 255, 0});
  expect_pixel(checks, "GL_FLAT quad: the fourth vertex's colour (near the third)", 60, 26, {255, 255, 0});
  // A polygon: its first vertex's colour.
  primitive(GL_POLYGON, {{0, 1, 1, 0, 34}, {1, 0, 0, 28, 34}, {0, 1, 0, 28, 62}, {0, 0, 1, 0, 62}});
  expect_pixel(checks, "GL_FLAT polygon: the first vertex's colour (near the third)", 26, 60, {0, 255, 255});
  // A quad strip of two quads: each in the colour of its last vertex (the 4th, then the 6th).
  primitive(GL_QUAD_STRIP, {{1, 0, 0, 34, 34},
                            {0, 1, 0, 34, 62},
                            {0, 0, 1, 48, 34},
                            {1, 0, 1, 48, 62},
                            {1, 1, 1, 62, 34},
                            {0, 1, 1, 62, 62}});
  expect_pixel(checks, "GL_FLAT quad strip: first quad in its 4th vertex's colour", 36, 36, {255, 0, 255});
  expect_pixel(checks, "GL_FLAT quad strip: second quad in its 6th vertex's colour", 60, 36, {0, 255, 255});
  // Back to smooth: inside a triangle from red to green the colour is a mix.
  glShadeModel(GL_SMOOTH);
  clear();
  primitive(GL_TRIANGLES, {{1, 0, 0, 0, 0}, {0, 1, 0, 64, 0}, {0, 1, 0, 64, 64}});
  const Rgb mixed = pixel(40, 8);
  checks.check("GL_SMOOTH after GL_FLAT interpolates again", mixed.r > 40 && mixed.g > 40,
               "pixel 40,8 is " + text(mixed));
}

void depth_read_back(Checks& checks) {
  clear();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(1, 1, 1);
  // Eye z −0.5 under glOrtho(…, −1, 1): normalised z 0.5, window depth 0.75.
  glBegin(GL_QUADS);
  glVertex3f(0, 0, -0.5f), glVertex3f(32, 0, -0.5f), glVertex3f(32, 32, -0.5f), glVertex3f(0, 32, -0.5f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  std::vector<std::uint32_t> depth(kSide * kSide);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, kSide, kSide, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
  const double inside = depth[8 * kSide + 8] / 4294967295.0, outside = depth[48 * kSide + 48] / 4294967295.0;
  checks.check("depth read-back: the square's depth 0.75", std::abs(inside - 0.75) < 1e-5,
               "read " + std::to_string(inside));
  checks.check("depth read-back: the cleared depth 1", std::abs(outside - 1.0) < 1e-5,
               "read " + std::to_string(outside));
  float one = 0;
  glReadPixels(8, 8, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &one);
  checks.check("depth read-back: GL_FLOAT of one pixel", std::abs(one - 0.75f) < 1e-5f, "read " + std::to_string(one));
  // The colour read after it is the frame's, not the depth's encoding.
  expect_pixel(checks, "depth read-back: the frame's colour untouched", 8, 8, {255, 255, 255});
}

// glPushAttrib/glPopAttrib restore exactly the groups of the mask pushed (GL 2.1 §6.1.14): the
// colour buffer bit the blend function and clear colour, the depth buffer bit the depth function
// and mask, the enable bit the enables; what the mask leaves out keeps its later value.
void attribute_stack(Checks& checks) {
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glBlendFunc(GL_ONE, GL_ONE);
  glDepthFunc(GL_ALWAYS);
  glEnable(GL_CULL_FACE);
  glPopAttrib();
  GLint source = 0, depth_func = 0;
  glGetIntegerv(GL_BLEND_SRC_RGB, &source);
  glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
  checks.check("attribute stack: GL_COLOR_BUFFER_BIT restores the blend function", source == GL_SRC_ALPHA,
               "source " + std::to_string(source));
  checks.check("attribute stack: GL_COLOR_BUFFER_BIT leaves the depth function", depth_func == GL_ALWAYS,
               "depth function " + std::to_string(depth_func));
  checks.check("attribute stack: GL_COLOR_BUFFER_BIT leaves the enables", glIsEnabled(GL_CULL_FACE) == GL_TRUE);
  glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glPopAttrib();
  GLboolean depth_mask = GL_FALSE;
  glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  checks.check("attribute stack: GL_DEPTH_BUFFER_BIT restores the depth function and mask",
               depth_func == GL_ALWAYS && depth_mask == GL_TRUE, "depth function " + std::to_string(depth_func));
  checks.check("attribute stack: GL_ENABLE_BIT restores the enables", glIsEnabled(GL_CULL_FACE) == GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDepthFunc(GL_LESS);
  glBlendFunc(GL_ONE, GL_ZERO);
}

}  // namespace

int run_gl_self_test() {
  static gl::HeadlessContext canvas(kSide, kSide);
  glViewport(0, 0, kSide, kSide);
  Checks checks;
  display_lists(checks);
  flat_shading(checks);
  depth_read_back(checks);
  attribute_stack(checks);
  std::printf("legacy-GL checks: %d failed\n", checks.failed);
  return checks.failed;
}

}  // namespace cglab::web
