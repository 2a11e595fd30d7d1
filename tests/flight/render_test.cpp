// Pixel checks on headless renders of the flight lab (Assignment 3 Part II): shadows darker than
// the lit ground exactly where the shadow matrix says; the stencil keeps overlapping shadows one
// shade and keeps them on the ground; switching specular off only removes highlights; each light
// term shows; lighting stays visible through the textures (GL_MODULATE). The teaching views
// (docs/teaching-views.md): the matrix-stack trace agrees with GL at every node, main and shadow pass;
// the stencil view shows 2 exactly where the shadows darken the ground, and leaves the picture
// alone when off.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/image.h"
#include "flight/matrix_expect.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/flight/flight_view.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

constexpr int kWidth = 320, kHeight = 180;

struct Frame {
  Image image;
  Mat4d projection, view;
  double luminance(int x, int y) const {
    const auto* p = image.at(x, y);
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  }
  // Pixel (column, PNG row) where a world point lands, through the projection and the view GL used.
  std::pair<int, int> pixel_of(const Vec3d& world) const {
    const Vec4d clip = projection * (view * Vec4d(world, 1));
    const double x = (clip.x / clip.w + 1) / 2 * kWidth, y = (clip.y / clip.w + 1) / 2 * kHeight;
    return {static_cast<int>(std::floor(x)), kHeight - 1 - static_cast<int>(std::floor(y))};
  }
};

class FlightRender : public ::testing::Test {
 protected:
  FlightRender() : context_(kWidth, kHeight) { view_.setup(); }
  ~FlightRender() override { view_.teardown(); }
  Frame render() {
    glViewport(0, 0, kWidth, kHeight);
    view_.draw(kWidth, kHeight);
    glFinish();
    return {gl::read_pixels(kWidth, kHeight), view_.projection(), view_.main_pass_nodes().front().modelview};
  }
  void set(const std::string& assignment) { lab_.controls().set(assignment); }
  void act(const std::string& actions) { lab_.controls().invoke_all(actions); }
  // Where the light projects a helicopter's body centre onto the ground.
  Vec3d shadow_of_body(int k) const {
    const Vec3d p = lab_.scene().helicopters[static_cast<std::size_t>(k)].pose.translation();
    const Vec3d l = lab_.scene().light.position;
    return l + (p - l) * (l.y / (l.y - p.y));
  }

  gl::HeadlessContext context_;
  FlightModel lab_{test_lab_context()};
  FlightView view_{lab_};
};

bool same_pixel(const Image& a, const Image& b, int x, int y, int tolerance = 0) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > tolerance) return false;
  return true;
}

TEST_F(FlightRender, ShadowIsDarkerThanTheLitGroundWhereTheLightProjectsIt) {
  for (const char* light : {"", "light.x+ light.x+ light.x+ light.x+ light.z- light.z-"}) {
    act(light);
    const Frame with = render();
    set("shadows=false");
    const Frame without = render();
    set("shadows=true");
    for (int k = 0; k < 2; ++k) {
      const auto [x, y] = with.pixel_of(shadow_of_body(k));
      ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight) << "shadow of heli" << k << " is off screen";
      EXPECT_LT(with.luminance(x, y), 0.7 * without.luminance(x, y)) << "heli" << k << " at " << x << "," << y;
      EXPECT_GT(without.luminance(x, y), 30) << "the ground there should be lit";
    }
  }
}

// Ratio of shadowed to unshadowed luminance over every pixel the shadows changed.
struct ShadowShades {
  int pixels = 0, darker_than_single = 0;
  double min_ratio = 1, max_ratio = 0;
};
ShadowShades shades(const Frame& shadowed, const Frame& plain, double alpha) {
  ShadowShades s;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double before = plain.luminance(x, y), after = shadowed.luminance(x, y);
      if (same_pixel(shadowed.image, plain.image, x, y, 1) || before < 40) continue;
      const double ratio = after / before;
      ++s.pixels;
      s.min_ratio = std::min(s.min_ratio, ratio);
      s.max_ratio = std::max(s.max_ratio, ratio);
      if (ratio < (1 - alpha) * (1 - alpha / 2)) ++s.darker_than_single;  // well below one layer's shade
    }
  return s;
}

TEST_F(FlightRender, StencilPreventsDoubleDarkeningWhereShadowsOverlap) {
  // Move heli1 so its shadow falls across heli0's (and each helicopter's parts overlap anyway).
  act("heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ heli1.yaw+ "
      "heli1.forward+ heli1.forward+ heli1.forward+ heli1.forward+ heli1.forward+ heli1.forward+ heli1.forward+ "
      "heli1.forward+");
  const double alpha = 0.5;
  set("shadows.alpha=0.5");
  const Frame single = render();
  set("shadows=false");
  const Frame plain = render();
  set("shadows=true");
  set("shadows.stencil=false");
  const Frame unstenciled = render();
  const ShadowShades with = shades(single, plain, alpha), without = shades(unstenciled, plain, alpha);
  ASSERT_GT(with.pixels, 500);
  // Without the stencil the overlaps show as a second, darker shade: the scene does overlap.
  EXPECT_GT(without.darker_than_single, 200);
  // With it every shadowed pixel is darkened exactly once: one shade, (1 − alpha).
  EXPECT_EQ(with.darker_than_single, 0);
  EXPECT_GT(with.min_ratio, (1 - alpha) - 0.06);
  EXPECT_LT(with.max_ratio, (1 - alpha) + 0.06);
}

TEST_F(FlightRender, StencilKeepsShadowsOnTheGround) {
  // Fly heli0 toward the ground's +x edge and light it from the -x side, looking +x: its shadow
  // falls past the edge, where only sky is behind.
  std::string fly;
  for (int i = 0; i < 18; ++i) fly += "heli0.yaw- ";
  for (int i = 0; i < 28; ++i) fly += "heli0.forward+ ";
  act(fly);
  set("light.position=-6,9,0");
  set("camera.azimuth=-90");
  set("camera.elevation=40");
  const Frame stenciled = render();
  set("shadows=false");
  const Frame plain = render();
  set("shadows=true");
  set("shadows.stencil=false");
  const Frame spilled = render();
  const auto* sky = plain.image.at(kWidth / 2, 0);  // the top row is background (nothing drawn) in this view
  int sky_pixels = 0, darkened_sky_stenciled = 0, darkened_sky_spilled = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto* p = plain.image.at(x, y);
      if (p[0] != sky[0] || p[1] != sky[1] || p[2] != sky[2]) continue;
      ++sky_pixels;
      if (!same_pixel(stenciled.image, plain.image, x, y)) ++darkened_sky_stenciled;
      if (!same_pixel(spilled.image, plain.image, x, y)) ++darkened_sky_spilled;
    }
  ASSERT_GT(sky_pixels, 1000);
  EXPECT_GT(darkened_sky_spilled, 100) << "the test view should make the shadow spill past the edge";
  EXPECT_EQ(darkened_sky_stenciled, 0);
}

TEST_F(FlightRender, SpecularOffChangesOnlyHighlightPixels) {
  const Frame lit = render();
  act("light.specular");
  const Frame matte = render();
  int changed = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      for (int c = 0; c < 3; ++c) {
        // The specular term only ever adds light: nothing may get brighter without it.
        EXPECT_LE(int(matte.image.at(x, y)[c]), int(lit.image.at(x, y)[c]) + 1) << x << "," << y;
        if (c == 0 && !same_pixel(lit.image, matte.image, x, y, 2)) ++changed;
      }
  const int total = kWidth * kHeight;
  EXPECT_GT(changed, total / 1000) << "no visible highlights in the default view";
  EXPECT_LT(changed, total / 4) << "specular changed far more than highlights";
}

TEST_F(FlightRender, EachLightTermIsVisibleAndAllOffLeavesLitSurfacesBlack) {
  const auto body = [this](const Frame& f) {
    const auto [x, y] = f.pixel_of(lab_.scene().helicopters[0].pose.translation() + Vec3d{0, 0, 0.2});
    EXPECT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight);
    return f.luminance(std::clamp(x, 0, kWidth - 1), std::clamp(y, 0, kHeight - 1));
  };
  set("axes=false");  // the body axes are drawn on top, right where we look
  const Frame all = render();
  act("light.ambient");
  const Frame no_ambient = render();
  act("light.ambient light.diffuse");
  const Frame no_diffuse = render();
  act("light.diffuse light.specular light.ambient light.diffuse");  // now all three are off
  const Frame none = render();
  EXPECT_LT(body(no_ambient), body(all) - 5);
  EXPECT_LT(body(no_diffuse), body(all) - 20);
  EXPECT_EQ(body(none), 0);
  // The ground, too, goes black; the sky and the unlit light marker stay.
  const auto [gx, gy] = none.pixel_of({4, 0, 3});
  ASSERT_TRUE(gx >= 0 && gx < kWidth && gy >= 0 && gy < kHeight);
  EXPECT_EQ(none.luminance(gx, gy), 0);
  EXPECT_GT(none.luminance(kWidth / 2, 0), 100);
}

TEST_F(FlightRender, LightingStaysVisibleOnTexturedSurfaces) {
  const Vec3d ground_point{4, 0, 3};  // lit, in view, in no shadow
  const Frame textured = render();
  act("light.diffuse");
  const Frame textured_no_diffuse = render();
  act("light.diffuse");
  set("textures=false");
  const Frame plain = render();
  const auto [x, y] = textured.pixel_of(ground_point);
  ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight);
  EXPECT_LT(textured_no_diffuse.luminance(x, y), 0.7 * textured.luminance(x, y));  // GL_MODULATE, not GL_REPLACE
  // The texture changes the image (both textures are on screen).
  int differ = 0;
  for (int yy = 0; yy < kHeight; ++yy)
    for (int xx = 0; xx < kWidth; ++xx) differ += !same_pixel(textured.image, plain.image, xx, yy, 3);
  EXPECT_GT(differ, kWidth * kHeight / 10);
}

TEST_F(FlightRender, MainPassModelviewsAreReadBackOncePerNode) {
  act("heli0.door+ heli0.mast+");
  render();
  const auto& nodes = view_.main_pass_nodes();
  ASSERT_EQ(nodes.size(), 1 + 2 * lab_.scene().model().parts.size());
  const auto graph = lab_.scene().graph();
  // Read back from GL (floats) equals the graph's composition (doubles) along each path.
  std::vector<Mat4d> total(graph.size());
  total[0] = graph[0].edge;
  for (std::size_t i = 0; i < graph.size(); ++i)
    for (const std::size_t c : graph[i].children) total[c] = total[i] * graph[c].edge;
  for (std::size_t i = 0; i < graph.size(); ++i) {
    EXPECT_EQ(nodes[i].path, graph[i].path);
    EXPECT_TRUE(flight_test::matrices_near(nodes[i].modelview, total[i], 2e-4)) << graph[i].path;
  }
}

// KHR_debug reports each glPushDebugGroup to the debug callback: collect the names pushed.
void GLAPIENTRY record_group(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum /*severity*/, GLsizei length,
                             const GLchar* message, const void* user) {
  if (type != GL_DEBUG_TYPE_PUSH_GROUP) return;
  auto* names = static_cast<std::vector<std::string>*>(const_cast<void*>(user));
  names->emplace_back(message, length < 0 ? std::strlen(message) : static_cast<std::size_t>(length));
}

TEST_F(FlightRender, DebugGroupsNameWorldHelicoptersPartsAndShadows) {
  std::vector<std::string> names;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(record_group, &names);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  render();
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  if (names.empty()) GTEST_SKIP() << "this GL does not report debug groups to the callback";
  for (const auto& node : view_.main_pass_nodes())
    EXPECT_EQ(std::count(names.begin(), names.end(), node.path), 1) << node.path;
  EXPECT_EQ(std::count(names.begin(), names.end(), "shadows"), 1);
  EXPECT_EQ(names.front(), "world");
}

TEST_F(FlightRender, MatrixStackTraceAgreesWithGlAtEveryNodeOfBothPasses) {
  act("heli0.door+ heli1.mast+ heli1.rotor+");
  render();
  const MatrixStackTrace& trace = view_.trace();
  EXPECT_TRUE(trace.balanced());
  int nodes = 0, shadow_nodes = 0;
  for (const auto& step : trace.steps()) {
    if (step.kind != MatrixStackTrace::Step::Kind::Node) continue;
    ++nodes;
    shadow_nodes += step.text.rfind("shadow:", 0) == 0;
    ASSERT_TRUE(step.gl_modelview.has_value()) << step.text;
    EXPECT_TRUE(flight_test::matrices_near(step.modelview, *step.gl_modelview, 2e-4)) << step.text;
  }
  const std::size_t parts = lab_.scene().model().parts.size();
  EXPECT_EQ(shadow_nodes, static_cast<int>(2 * parts)) << "both helicopters cast a shadow in the default scene";
  EXPECT_EQ(nodes, static_cast<int>(1 + 2 * parts + 1 + 2 * parts))
      << "world, the main pass, the light, the shadow pass";
  // Every main-pass node of the trace is the node the dump reads back, in the same order.
  std::vector<std::string> traced;
  for (const auto& step : trace.steps())
    if (step.kind == MatrixStackTrace::Step::Kind::Node && step.text.rfind("shadow:", 0) != 0 && step.text != "light")
      traced.push_back(step.text);
  std::vector<std::string> dumped;
  for (const auto& n : view_.main_pass_nodes()) dumped.push_back(n.path);
  EXPECT_EQ(traced, dumped);
  // The shadow pass's body node: view · S · pose, from the scene's own pieces (not from the trace).
  const auto& h = lab_.scene().helicopters[1];
  const int at = trace.find_node("shadow:heli1/body");
  ASSERT_GE(at, 0);
  const Mat4d want = lab_.scene().view() * flight::shadow_matrix(lab_.scene().light, lab_.scene().ground) * h.pose;
  EXPECT_TRUE(flight_test::matrices_near(trace.steps()[static_cast<std::size_t>(at)].modelview, want, 1e-9));
}

// Pixels whose stencil is 2 (ground darkened by a shadow), read back from GL after a frame.
int shadowed_stencil_pixels() {
  std::vector<unsigned char> stencil(static_cast<std::size_t>(kWidth) * kHeight);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, kWidth, kHeight, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  return static_cast<int>(std::count(stencil.begin(), stencil.end(), 2));
}

// The light lowered through the helicopters' height: only the parts below it cast a shadow, so
// the shadowed area shrinks step by step instead of vanishing at once when the light first
// reaches a helicopter's top, and is gone only once the light is below every helicopter.
TEST_F(FlightRender, ShadowShrinksGraduallyAsTheLightSinksThroughTheHelicopters) {
  const flight::FlightScene& scene = lab_.scene();
  const double top = std::max(scene.highest_point(0), scene.highest_point(1));
  const double bottom = std::min(scene.lowest_point(0), scene.lowest_point(1));
  // Above a body's centre the light has a large part of that helicopter below it; lower down only
  // the skids are, and their shadow is thrown far, off the ground in view.
  const double lowest_centre =
      std::min(scene.helicopters[0].pose.translation().y, scene.helicopters[1].pose.translation().y);
  std::vector<std::pair<double, int>> sweep;  // (light y, stencil 2 count)
  for (double y = top + 0.3; y > bottom - 0.3; y -= 0.1) {
    set("light.position=1," + std::to_string(y) + ",3.5");
    render();
    sweep.emplace_back(y, shadowed_stencil_pixels());
  }
  ASSERT_GT(sweep.front().second, 1000) << "the light above both helicopters: both shadows";
  int steps_down = 0, previous = sweep.front().second;
  for (const auto& [y, count] : sweep) {
    if (y > lowest_centre) {
      EXPECT_GT(count, 100) << "light at y = " << y << ", above a helicopter's centre";
    } else if (y < bottom - 0.05) {
      EXPECT_EQ(count, 0) << "light at y = " << y << ", below every helicopter";
    }
    steps_down += count < previous;
    previous = count;
  }
  EXPECT_GE(steps_down, 10) << "the shadow falls in many steps, not at once";
}

TEST_F(FlightRender, StencilViewShowsTwoExactlyWhereTheShadowsDarkenTheGround) {
  set("axes=false");
  const Frame shadowed = render();
  set("shadows=false");
  const Frame plain = render();
  set("shadows=true");
  set("view.stencil=full");
  const Frame stencil = render();
  const auto color_of = [](unsigned v) {
    const Vec3f c = FlightView::stencil_color(v);
    return std::array<int, 3>{int(c.x * 255 + 0.5f), int(c.y * 255 + 0.5f), int(c.z * 255 + 0.5f)};
  };
  const auto is = [&](int x, int y, unsigned v) {
    const auto want = color_of(v);
    const auto* p = stencil.image.at(x, y);
    return p[0] == want[0] && p[1] == want[1] && p[2] == want[2];
  };
  int twos = 0, darkened_not_two = 0, two_not_darkened = 0, unknown = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool darkened = shadowed.luminance(x, y) < plain.luminance(x, y) - 3;
      if (is(x, y, 2)) {
        ++twos;
        two_not_darkened += !darkened;
      } else if (is(x, y, 0) || is(x, y, 1)) {
        darkened_not_two += darkened;
      } else {
        ++unknown;
      }
    }
  EXPECT_EQ(unknown, 0) << "every pixel of the full stencil view is a stencil color";
  EXPECT_GT(twos, 500);
  // Only the stencilled shadow pass darkens: every darkened pixel holds 2.
  EXPECT_EQ(darkened_not_two, 0);
  // A 2 that is not darker lies under a helicopter or the light marker, drawn after the shadows.
  EXPECT_LT(two_not_darkened, twos / 5);
  // The corner view covers the bottom-left third only; the rest is the picture as before.
  set("view.stencil=corner");
  const Frame corner = render();
  int changed_outside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool inside = x < kWidth / 3 && y >= kHeight - kHeight / 3;
      if (!inside) changed_outside += !same_pixel(corner.image, shadowed.image, x, y);
    }
  EXPECT_EQ(changed_outside, 0);
  set("view.stencil=off");
  int changed = 0;
  const Frame off = render();
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) changed += !same_pixel(off.image, shadowed.image, x, y);
  EXPECT_EQ(changed, 0);
}

int differing_pixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) n += !same_pixel(a, b, x, y);
  return n;
}

// The axes toggles have keys (b: world and body axes, B: every subpart's axes), no key
// of the lab acts twice, and a toggle pressed twice gives back the same picture.
TEST_F(FlightRender, KeysBAndShiftBToggleTheBodyAndSubpartAxes) {
  std::vector<std::string> keys;
  for (const Action& a : lab_.controls().actions())
    if (!a.key.empty()) keys.push_back(a.key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << "a key bound to two actions";
  const Action* body_axes = lab_.controls().find_action_by_key("b");
  const Action* part_axes = lab_.controls().find_action_by_key("B");
  ASSERT_TRUE(body_axes && part_axes);
  const auto value = [this](const char* key) { return lab_.controls().find_parameter(key)->value(); };
  const Frame start = render();
  EXPECT_EQ(value("axes.parts"), "false");
  act(part_axes->name);
  EXPECT_EQ(value("axes.parts"), "true");
  EXPECT_GT(differing_pixels(render().image, start.image), 50);
  act(part_axes->name);
  EXPECT_EQ(differing_pixels(render().image, start.image), 0);
  act(body_axes->name);
  EXPECT_EQ(value("axes"), "false");
  EXPECT_GT(differing_pixels(render().image, start.image), 50);
}

}  // namespace
}  // namespace cglab
