// The raster lab in a headless GL context: what glDrawPixels puts on screen is the frame buffer
// that the scan converter fills for the same clicks (each pixel a zoom × zoom block), clicks and
// mouse presses map window pixels to frame-buffer pixels and are recorded as `click:X,Y` actions,
// the actions do what they say, and the frame buffer is drawn inside the `framebuffer` debug group.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"
#include "exact_coverage.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/raster/raster_view.h"
#include "raster/scan_convert.h"
#include "support/lab_under_test.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

// Window pixel (x, y from the bottom) of a read-back image whose row 0 is the top row.
raster::Rgb8 window_pixel(const Image& image, int x, int y) {
  const std::uint8_t* p = image.at(x, image.height - 1 - y);
  return {p[0], p[1], p[2]};
}

Image render(RasterView& view, int width, int height) {
  glViewport(0, 0, width, height);
  view.draw(width, height);
  glFinish();
  return gl::read_pixels(width, height);
}

// The frame buffer the lab should show for these triangles (red, green, blue in click order).
raster::FrameBuffer expected(int width, int height, const std::vector<raster::Triangle>& triangles) {
  raster::FrameBuffer frame(width, height);
  for (const auto& t : triangles) scan_convert_triangle(frame, t[0], t[1], t[2]);
  return frame;
}

raster::Triangle rgb_triangle(int x0, int y0, int x1, int y1, int x2, int y2) {
  return {raster::Vertex{x0, y0, {255, 0, 0}}, raster::Vertex{x1, y1, {0, 255, 0}},
          raster::Vertex{x2, y2, {0, 0, 255}}};
}

// Every window pixel over the frame buffer shows its frame-buffer pixel.
void expect_shows(const Image& image, const raster::FrameBuffer& frame, int origin_x, int origin_y, int zoom) {
  int mismatches = 0;
  for (int y = 0; y < frame.height() * zoom; ++y)
    for (int x = 0; x < frame.width() * zoom; ++x)
      if (window_pixel(image, origin_x + x, origin_y + y) != frame.pixel(x / zoom, y / zoom)) ++mismatches;
  EXPECT_EQ(mismatches, 0);
}

class RasterLab : public ::testing::Test {
 protected:
  gl::HeadlessContext context_{660, 500};
  testing::LabUnderTest<RasterModel, RasterView> lab_{test_lab_context()};
};

TEST_F(RasterLab, ShowsTheScanConvertedFrameBufferZoomed) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.invoke_all("click:3,4 click:70,12 click:30,57 click:-20,50 click:79,59 click:10,59");
  const Image image = render(lab_.view, 660, 500);
  // 80 × 60 at zoom 8 is 640 × 480, centered in 660 × 500.
  expect_shows(image, expected(80, 60, {rgb_triangle(3, 4, 70, 12, 30, 57), rgb_triangle(-20, 50, 79, 59, 10, 59)}), 10,
               10, 8);
  EXPECT_EQ(window_pixel(image, 5, 5), (raster::Rgb8{41, 43, 48}));  // the window around it is not the buffer
}

// A window too small for the zoom asked for shows the whole frame buffer at the largest zoom that
// fits (at 320 × 240 the 80 × 60 buffer at zoom 8 once showed only its middle), and clicks
// map through that zoom.
TEST_F(RasterLab, SmallWindowFitsTheWholeFrameBuffer) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.invoke_all("click:0,0 click:79,0 click:0,59");
  const raster::FrameBuffer frame = expected(80, 60, {rgb_triangle(0, 0, 79, 0, 0, 59)});
  // 330 × 250: zoom 4 fits (320 × 240) with a 5-pixel margin; zoom 8 would not.
  expect_shows(render(lab_.view, 330, 250), frame, 5, 5, 4);
  // 100 × 70: only zoom 1 fits.
  expect_shows(render(lab_.view, 100, 70), frame, 10, 5, 1);
  std::vector<std::string> events;
  controls.set_observer([&](const std::string& e) { events.push_back(e); });
  render(lab_.view, 330, 250);
  MouseEvent e;
  e.type = MouseEvent::Type::Press;
  e.x = 5 + 79 * 4 + 2, e.y = 5 + 59 * 4 + 1;  // the top-right pixel at the fitted zoom 4
  EXPECT_TRUE(lab_.view.mouse(e));
  EXPECT_EQ(events, (std::vector<std::string>{"action click:79,59"}));
}

TEST_F(RasterLab, MousePressesBecomeRecordedClicks) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.set("zoom=4");
  std::vector<std::string> events;
  controls.set_observer([&](const std::string& e) { events.push_back(e); });
  render(lab_.view, 660, 500);  // the lab learns the window size; 320 × 240 now sits at (170, 130)
  auto press = [&](double x, double y) {
    MouseEvent e;
    e.type = MouseEvent::Type::Press;
    e.x = x, e.y = y;
    EXPECT_TRUE(lab_.view.mouse(e));
  };
  press(170 + 5 * 4 + 1.5, 130 + 6 * 4 + 3.9);  // inside frame-buffer pixel (5, 6)
  press(170 + 75 * 4, 130 + 10 * 4);            // the corner of pixel (75, 10)
  press(170 + 40 * 4 + 2, 130 + 59 * 4 + 2);    // pixel (40, 59)
  EXPECT_EQ(events, (std::vector<std::string>{"action click:5,6", "action click:75,10", "action click:40,59"}));
  const Image image = render(lab_.view, 660, 500);
  expect_shows(image, expected(80, 60, {rgb_triangle(5, 6, 75, 10, 40, 59)}), 170, 130, 4);
}

// Step mode: the window shows the last triangle's pixels up to the current step — after
// k line steps exactly the lines y0 … y0 + k − 1, a pixel step back takes off the last pixel,
// earlier triangles stay whole — and leaving step mode shows the whole frame buffer again.
TEST_F(RasterLab, StepModeShowsTheScanConversionUpToTheCurrentStep) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.set("width=20");
  controls.set("height=10");
  controls.set("zoom=2");
  const raster::Triangle first = rgb_triangle(0, 6, 19, 6, 19, 9), last = rgb_triangle(1, 1, 18, 3, 6, 8);
  controls.invoke_all("click:0,6 click:19,6 click:19,9 click:1,1 click:18,3 click:6,8");
  const raster::FrameBuffer whole = expected(20, 10, {first, last});
  // The frame buffer with the last triangle's pixels on lines below `below_y`, and up to x_end on line below_y.
  auto partial = [&](int below_y, int x_end) {
    raster::FrameBuffer frame = expected(20, 10, {first});
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 20; ++x)
        if ((y < below_y || (y == below_y && x <= x_end)) &&
            raster::testing::inside_closed_triangle(last[0], last[1], last[2], x, y))
          frame.set_pixel(x, y, whole.pixel(x, y));
    return frame;
  };
  controls.invoke_all("step.line+ step.line+ step.line+");  // lines 1, 2, 3
  {
    SCOPED_TRACE("check 1");
    expect_shows(render(lab_.view, 660, 500), partial(4, -1), 310, 240, 2);
  }
  EXPECT_NE(lab_.model.status().find("step "), std::string::npos) << lab_.model.status();
  controls.invoke("step.pixel-");  // the last pixel of line 3 taken back
  int last_x = -1;
  for (int x = 0; x < 20; ++x)
    if (raster::testing::inside_closed_triangle(last[0], last[1], last[2], x, 3)) last_x = x;
  {
    SCOPED_TRACE("check 2");
    expect_shows(render(lab_.view, 660, 500), partial(3, last_x - 1), 310, 240, 2);
  }
  controls.invoke_all(
      "step.pixel+ step.pixel+ step.pixel+");  // line 3's last pixel, line 4's own step, its first pixel
  int first_x = 20;
  for (int x = 19; x >= 0; --x)
    if (raster::testing::inside_closed_triangle(last[0], last[1], last[2], x, 4)) first_x = x;
  {
    SCOPED_TRACE("check 3");
    expect_shows(render(lab_.view, 660, 500), partial(4, first_x), 310, 240, 2);
  }
  controls.invoke("step.line-");  // back to the end of line 3
  {
    SCOPED_TRACE("check 4");
    expect_shows(render(lab_.view, 660, 500), partial(4, -1), 310, 240, 2);
  }
  controls.invoke("step.start");
  {
    SCOPED_TRACE("check 5");
    expect_shows(render(lab_.view, 660, 500), expected(20, 10, {first}), 310, 240, 2);
  }
  controls.invoke("step.end");
  {
    SCOPED_TRACE("check 6");
    expect_shows(render(lab_.view, 660, 500), whole, 310, 240, 2);
  }
  controls.invoke("step.start");
  controls.invoke("step");  // off: the whole frame buffer
  {
    SCOPED_TRACE("check 7");
    expect_shows(render(lab_.view, 660, 500), whole, 310, 240, 2);
  }
  // A new triangle restarts the steps.
  controls.invoke_all("step click:2,2 click:9,2 click:2,7 step.line+");
  const raster::Triangle third = rgb_triangle(2, 2, 9, 2, 2, 7);
  raster::FrameBuffer one_line = whole;
  for (int x = 2; x <= 9; ++x) one_line.set_pixel(x, 2, expected(20, 10, {first, last, third}).pixel(x, 2));
  {
    SCOPED_TRACE("check 8");
    expect_shows(render(lab_.view, 660, 500), one_line, 310, 240, 2);
  }
}

// Step mode: dragging a vertex of the last triangle moves it through the recorded `move` action
// (the scan lines reached are kept, now of the moved triangle), a press elsewhere still adds a click.
TEST_F(RasterLab, StepModeDragsVerticesThroughRecordedMoves) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.set("width=20");
  controls.set("height=10");
  controls.set("zoom=2");
  EXPECT_THROW(controls.invoke("move:0,1,1"), Error);  // no triangle yet
  controls.invoke_all("click:1,1 click:18,3 click:6,8 step.line+ step.line+");
  std::vector<std::string> events;
  controls.set_observer([&](const std::string& e) { events.push_back(e); });
  render(lab_.view, 660, 500);  // 40 × 20 window pixels at (310, 240)
  auto event = [&](MouseEvent::Type type, int x, int y) {
    MouseEvent e;
    e.type = type;
    e.x = 310 + x * 2 + 1, e.y = 240 + y * 2 + 1;
    return lab_.view.mouse(e);
  };
  EXPECT_TRUE(event(MouseEvent::Type::Press, 18, 3));  // grabs vertex 1
  EXPECT_TRUE(event(MouseEvent::Type::Move, 17, 3));
  EXPECT_TRUE(event(MouseEvent::Type::Move, 15, 1));
  EXPECT_TRUE(event(MouseEvent::Type::Release, 15, 1));
  EXPECT_FALSE(event(MouseEvent::Type::Move, 12, 1));  // released: no more moves
  EXPECT_EQ(events, (std::vector<std::string>{"action move:1,17,3", "action move:1,15,1"}));
  // Two line steps are kept: the moved triangle's lines 1 and 2.
  const raster::Triangle moved = rgb_triangle(1, 1, 15, 1, 6, 8);
  const raster::FrameBuffer whole = expected(20, 10, {moved});
  raster::FrameBuffer two_lines(20, 10);
  for (int y = 1; y <= 2; ++y)
    for (int x = 0; x < 20; ++x)
      if (raster::testing::inside_closed_triangle(moved[0], moved[1], moved[2], x, y))
        two_lines.set_pixel(x, y, whole.pixel(x, y));
  expect_shows(render(lab_.view, 660, 500), two_lines, 310, 240, 2);
  controls.invoke("step.end");
  expect_shows(render(lab_.view, 660, 500), whole, 310, 240, 2);
  events.clear();
  EXPECT_TRUE(event(MouseEvent::Type::Press, 3, 7));  // not a vertex: a click
  EXPECT_EQ(events, (std::vector<std::string>{"action click:3,7"}));
  EXPECT_THROW(controls.invoke("move:3,1,1"), Error);
  EXPECT_THROW(controls.invoke("move:1,1"), Error);
}

TEST_F(RasterLab, ActionsClearUndoRandomZoomAndResize) {
  Controls& controls = lab_.model.controls();
  controls.set("overlay=false");
  controls.set("width=20");
  controls.set("height=10");
  controls.set("zoom=2");
  controls.invoke_all("click:0,0 click:19,0 click:0,9");
  const raster::FrameBuffer one = expected(20, 10, {rgb_triangle(0, 0, 19, 0, 0, 9)});
  expect_shows(render(lab_.view, 660, 500), one, 310, 240, 2);
  controls.invoke_all("click:19,9 click:5,9");  // two pending clicks, shown as crosses
  controls.invoke("undo");                      // takes back the pending clicks only
  expect_shows(render(lab_.view, 660, 500), one, 310, 240, 2);
  controls.invoke("undo");  // then the triangle
  const raster::FrameBuffer black(20, 10);
  expect_shows(render(lab_.view, 660, 500), black, 310, 240, 2);
  controls.invoke("random");
  controls.invoke("zoom-in");
  const Image random = render(lab_.view, 660, 500);
  int lit = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 80; ++x) lit += window_pixel(random, 290 + x, 230 + y) != raster::Rgb8{0, 0, 0};
  EXPECT_GT(lit, 0);
  controls.invoke("clear");
  expect_shows(render(lab_.view, 660, 500), black, 290, 230, 4);
  EXPECT_THROW(controls.invoke("click:1"), Error);
  EXPECT_THROW(controls.invoke("click:1,x"), Error);
}

// Step mode with the overlay (stepping "on a pixel grid"): faint lines on the pixel
// boundaries over black pixels far from the triangle; without step mode those pixels stay black.
TEST_F(RasterLab, StepModeOverlayDrawsThePixelGrid) {
  Controls& controls = lab_.model.controls();
  controls.set("width=20");
  controls.set("height=10");
  controls.set("zoom=8");
  controls.invoke_all("overlay click:1,1 click:5,1 click:1,4");
  // 160 × 80 at (250, 210); frame-buffer pixel (15, 7) is black, its left boundary at window x 250 + 15·8.
  const auto column_lit = [&](const Image& image, int window_x) {
    int lit = 0;
    for (int y = 210 + 7 * 8 + 1; y < 210 + 8 * 8 - 1; ++y)
      lit += window_pixel(image, window_x, y) != raster::Rgb8{0, 0, 0};
    return lit;
  };
  EXPECT_EQ(column_lit(render(lab_.view, 660, 500), 250 + 15 * 8), 0);
  controls.invoke("step");
  const Image stepping = render(lab_.view, 660, 500);
  EXPECT_GT(column_lit(stepping, 250 + 15 * 8) + column_lit(stepping, 250 + 15 * 8 - 1), 4);
  EXPECT_EQ(column_lit(stepping, 250 + 15 * 8 + 4), 0);  // the middle of the pixel stays black
}

void GLAPIENTRY collect_group(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message,
                              const void* user) {
  if (type == GL_DEBUG_TYPE_PUSH_GROUP)
    static_cast<std::vector<std::string>*>(const_cast<void*>(user))->emplace_back(message, std::size_t(length));
}

TEST_F(RasterLab, DrawsTheFrameBufferInItsDebugGroup) {
  std::vector<std::string> groups;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(collect_group, &groups);
  lab_.model.controls().invoke_all("click:3,4 click:70,12 click:30,57");
  render(lab_.view, 660, 500);
  glDebugMessageCallback(nullptr, nullptr);
  glDisable(GL_DEBUG_OUTPUT);
  EXPECT_NE(std::find(groups.begin(), groups.end(), "framebuffer"), groups.end());
}

}  // namespace
}  // namespace cglab
