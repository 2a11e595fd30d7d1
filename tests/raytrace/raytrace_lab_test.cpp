// The ray-casting lab (labs/raytrace) in a headless GL context: the Mrays/s readout is shown from
// the first frame, as the rate the tracer achieved — never below the rays of that frame divided by
// the frame's whole time; and with the pixel inspector on, a click on the fitted image explains the
// image pixel under the pointer and frames it on screen; Open scene… with a file
// that does not parse leaves the picture as it was and says why.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/raytrace/model/raytrace_model.h"
#include "labs/raytrace/raytrace_view.h"
#include "support/lab_under_test.h"
#include "support/scratch_folder.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

// The lab's model and its view, set up in the test's GL context.
using Raytrace = testing::LabUnderTest<RaytraceModel, RaytraceView>;

double readout(const std::string& status) {
  const auto unit = status.find(" Mrays/s");
  if (unit == std::string::npos) return -1;
  const auto start = status.rfind(' ', unit - 1);
  return std::stod(status.substr(start + 1, unit - start - 1));
}

TEST(RaytraceLab, RateReadoutIsShownFromTheFirstFrame) {
  gl::HeadlessContext context(320, 240);
  // The readout divides by tracing time on the context's clock: this test needs one that moves.
  LabContext lab_context = test_lab_context();
  lab_context.now = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
  Raytrace lab(lab_context);
  lab.model.controls().set("scene=spheres.scene");
  lab.model.controls().set("budget_ms=0");  // one whole pass per frame
  lab.model.controls().set("passes=4");
  ASSERT_EQ(readout(lab.model.status()), 0.0) << lab.model.status();
  const auto start = std::chrono::steady_clock::now();
  lab.model.update(1.0 / 60);
  const double frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string status = lab.model.status();
  // "NAME: N objects, WxH, pass P/M, R Mrays/s": exactly one pass was traced, at least one ray per
  // pixel; the readout divides by tracing time only, which lies within the frame.
  int width = 0, height = 0, pass = 0, passes = 0;
  ASSERT_EQ(std::sscanf(status.c_str(), "%*[^:]: %*u objects, %dx%d, pass %d/%d", &width, &height, &pass, &passes), 4)
      << status;
  EXPECT_EQ(pass, 2) << status;
  const double rate = readout(status);
  EXPECT_GT(rate, 0.0) << status;
  EXPECT_GE(rate * 1.0001, width * height / frame_seconds / 1e6) << status;
}

TEST(RaytraceLab, InspectorClickExplainsThePixelUnderThePointer) {
  const int width = 700, height = 480;  // spheres.scene is 320 × 240: zoom 2, 30 pixels of margin left and right
  gl::HeadlessContext context(width, height);
  Raytrace lab(test_lab_context());
  lab.model.controls().set("scene=spheres.scene");
  lab.model.controls().invoke("toggle-inspector");
  lab.model.set_offline(true);
  lab.model.update(1.0 / 60);
  lab.view.draw(width, height);
  EXPECT_FALSE(lab.model.inspected());
  MouseEvent press;
  press.type = MouseEvent::Type::Press;
  press.x = 30 + 2 * 100 + 1.5, press.y = 2 * 70 + 0.5;  // inside image pixel (100, 70)
  EXPECT_TRUE(lab.view.mouse(press));
  ASSERT_TRUE(lab.model.inspected());
  EXPECT_EQ(lab.model.inspected()->i, 100);
  EXPECT_EQ(lab.model.inspected()->j, 70);
  glViewport(0, 0, width, height);
  lab.view.draw(width, height);
  glFinish();
  const Image image = gl::read_pixels(width, height);
  // The pixel's frame: a magenta square 8 window pixels wide about its center (231, 141).
  int magenta = 0;
  for (int y = 135; y <= 147; ++y)
    for (int x = 225; x <= 237; ++x) {
      const std::uint8_t* p = image.at(x, height - 1 - y);
      magenta += p[0] > 200 && p[1] < 120 && p[2] > 200;
    }
  EXPECT_GE(magenta, 20);
}

// The cast ray is drawn over the image in the scene camera: yellow from its origin to its hit.
TEST(RaytraceLab, CastRayIsDrawnFromItsOriginToItsHit) {
  const int width = 640, height = 480;  // spheres.scene, 320 × 240, at zoom 2 exactly
  gl::HeadlessContext context(width, height);
  Raytrace lab(test_lab_context());
  lab.model.controls().set("scene=spheres.scene");
  lab.model.set_offline(true);
  lab.model.update(1.0 / 60);
  const auto yellow_pixels = [&] {
    glViewport(0, 0, width, height);
    lab.view.draw(width, height);
    glFinish();
    const Image image = gl::read_pixels(width, height);
    int n = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const std::uint8_t* p = image.at(x, y);
        n += p[0] > 220 && p[1] > 180 && p[1] < 240 && p[2] < 60;
      }
    return n;
  };
  const int before = yellow_pixels();
  // From the left of the red sphere down onto the floor at (1.2, 0, −0.6): t = 1 on y = 0.
  lab.model.controls().set("ray.origin=-3,2.5,3");
  lab.model.controls().set("ray.direction=4.2,-2.5,-3.6");
  lab.model.controls().invoke("cast-ray");
  ASSERT_TRUE(lab.model.user_ray() && lab.model.user_ray()->hit);
  const int after = yellow_pixels();
  EXPECT_GT(after, before + 200) << "a 2-pixel yellow line across much of the view";
  lab.model.controls().invoke("clear-ray");
  EXPECT_EQ(yellow_pixels(), before);
}

TEST(RaytraceLab, OpenSceneWithABadFileKeepsThePictureAndSaysWhy) {
  const int width = 400, height = 300;
  gl::HeadlessContext context(width, height);
  Raytrace lab(test_lab_context());
  lab.model.controls().set("scene=spheres.scene");
  lab.model.set_offline(true);
  const auto picture = [&] {
    lab.model.update(1.0 / 60);
    glViewport(0, 0, width, height);
    lab.view.draw(width, height);
    glFinish();
    return gl::read_pixels(width, height);
  };
  const Image before = picture();
  const std::string status = lab.model.status();
  testing::ScratchFolder folder("raytrace-lab-open");
  const std::string bad = folder.at("bad.scene");
  std::ofstream(bad) << "image 8 8\nfrustum -1 1 -1 1 1\nmaterial m kd 1 1 1\nsphere 0 0 -3 -1 m\n";
  EXPECT_THROW(lab.model.controls().invoke("open-scene:" + bad), InputError);
  EXPECT_NE(lab.model.status().find("| cglab: " + bad + ":4: "), std::string::npos) << lab.model.status();
  EXPECT_EQ(lab.model.status().rfind(status.substr(0, status.find(',')), 0), 0u) << lab.model.status();  // same scene
  const Image after = picture();
  ASSERT_GT(std::count_if(before.pixels.begin(), before.pixels.end(), [](std::uint8_t v) { return v > 0; }), 0);
  EXPECT_TRUE(after.pixels == before.pixels) << "the picture changed";
}

}  // namespace
}  // namespace cglab
