// The raster lab's model without any GL context: clicks in frame-buffer pixels make the
// triangles the exact-coverage reference predicts, presses, drags and releases mean what the lab
// says (grab a vertex in step mode, else click; right: undo) and go through recorded actions, step
// mode shows exactly the scan lines reached, and the dump's step values agree with the edge
// intersections and the affine color computed here from the vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "exact_coverage.h"
#include "labs/raster/model/raster_model.h"
#include "support/json_reader.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

using raster::testing::affine_color;
using raster::testing::inside_closed_triangle;

raster::Triangle rgb_triangle(int x0, int y0, int x1, int y1, int x2, int y2) {
  return {raster::Vertex{x0, y0, {255, 0, 0}}, raster::Vertex{x1, y1, {0, 255, 0}},
          raster::Vertex{x2, y2, {0, 0, 255}}};
}

// The pixels of `triangle` on the lines y < below_y (and x ≤ x_end on line below_y) are lit, no other.
int coverage_mismatches(const raster::FrameBuffer& frame, const raster::Triangle& t, int below_y, int x_end) {
  int mismatches = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const bool expected =
          (y < below_y || (y == below_y && x <= x_end)) && inside_closed_triangle(t[0], t[1], t[2], x, y);
      mismatches += expected != (frame.pixel(x, y) != raster::Rgb8{0, 0, 0});
    }
  return mismatches;
}

testing::Json dump(const RasterModel& model) { return testing::JsonParser::parse(inspected_json(model)); }

class RasterModelTest : public ::testing::Test {
 protected:
  RasterModel model_{test_lab_context()};
  Controls& controls_ = model_.controls();
  std::vector<std::string> events_;
  void SetUp() override {
    controls_.set("width=20");
    controls_.set("height=10");
    controls_.set_observer([this](const std::string& e) { events_.push_back(e); });
  }
};

TEST_F(RasterModelTest, ThreeClicksMakeTheExactTriangle) {
  controls_.invoke_all("click:1,1 click:18,3");
  EXPECT_TRUE(model_.canvas().triangles().empty());
  EXPECT_EQ(model_.canvas().pending().size(), 2u);
  controls_.invoke("click:6,8");
  ASSERT_EQ(model_.canvas().triangles().size(), 1u);
  const raster::Triangle t = rgb_triangle(1, 1, 18, 3, 6, 8);
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 10, 0), 0);
  // Colors: the affine interpolation of red, green, blue, to within the 8-bit rounding.
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x)
      for (int c = 0; c < 3 && inside_closed_triangle(t[0], t[1], t[2], x, y); ++c)
        EXPECT_NEAR(model_.shown_frame().pixel(x, y)[std::size_t(c)], affine_color(t[0], t[1], t[2], c, x, y), 1.0)
            << x << "," << y;
  EXPECT_THROW(controls_.invoke("click:1"), Error);
  EXPECT_THROW(controls_.invoke("click:1,x"), Error);
}

TEST_F(RasterModelTest, PressesAreClicksOrUndoAndRecorded) {
  EXPECT_TRUE(model_.press(2, 3, 0));
  EXPECT_TRUE(model_.press(-4, 30, 0));  // outside the frame buffer: still a vertex (clipped later)
  EXPECT_TRUE(model_.press(0, 0, 1));    // right: undo the pending clicks
  EXPECT_FALSE(model_.press(5, 5, 2));   // middle: nothing
  EXPECT_FALSE(model_.drag(5, 5));       // nothing grabbed
  EXPECT_FALSE(model_.release());
  EXPECT_EQ(events_, (std::vector<std::string>{"action click:2,3", "action click:-4,30", "action undo"}));
  EXPECT_TRUE(model_.canvas().pending().empty());
}

TEST_F(RasterModelTest, StepModeDragMovesTheLastTrianglesVertex) {
  controls_.invoke_all("click:1,1 click:18,3 click:6,8 step.line+ step.line+");
  events_.clear();
  EXPECT_TRUE(model_.press(18, 3, 0));  // vertex 1: grabbed, no click
  EXPECT_TRUE(model_.drag(18, 3));      // not moved: no action
  EXPECT_TRUE(model_.drag(15, 1));
  EXPECT_TRUE(model_.release());
  EXPECT_FALSE(model_.drag(12, 1));
  EXPECT_EQ(events_, (std::vector<std::string>{"action move:1,15,1"}));
  // The two scan lines reached are kept, now of the moved triangle: y = 1 and 2.
  const raster::Triangle moved = rgb_triangle(1, 1, 15, 1, 6, 8);
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), moved, 3, -1), 0);
  EXPECT_TRUE(model_.press(3, 7, 0));  // not on a vertex: a click
  EXPECT_EQ(events_.back(), "action click:3,7");
  EXPECT_THROW(controls_.invoke("move:3,1,1"), Error);
}

TEST_F(RasterModelTest, StepModeShowsTheLinesReached) {
  const raster::Triangle t = rgb_triangle(1, 1, 18, 3, 6, 8);
  controls_.invoke_all("click:1,1 click:18,3 click:6,8 step");
  ASSERT_TRUE(model_.steps());
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 0, -1), 0);  // nothing yet
  // One step per visited line and one per pixel in the frame buffer: the reference's pixel count.
  std::size_t pixels = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) pixels += inside_closed_triangle(t[0], t[1], t[2], x, y);
  EXPECT_EQ(model_.steps()->steps().size(), pixels + 8);  // lines y = 1 … 8
  controls_.invoke_all("step.line+ step.line+ step.line+");
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 4, -1), 0);
  controls_.invoke("step.pixel+");  // line 4's own step: no pixel yet
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 4, -1), 0);
  controls_.invoke("step.pixel+");  // line 4's first pixel
  int first = 20;
  for (int x = 19; x >= 0; --x)
    if (inside_closed_triangle(t[0], t[1], t[2], x, 4)) first = x;
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 4, first), 0);
  controls_.invoke_all("step.line- step.line-");  // back to the end of line 3, then of line 2
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 3, -1), 0);
  controls_.invoke("step.end");
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 10, 0), 0);
  controls_.invoke("step");  // off: the whole frame buffer
  EXPECT_FALSE(model_.steps());
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), t, 10, 0), 0);
}

// The dump's step values against the spec's formulas evaluated here: xL, xR on the edges through
// the sorted vertices, the edge switching from L01 to L12 at y1, and the pixel's R the affine color.
TEST_F(RasterModelTest, DumpsTheStepValuesTheSpecDefines) {
  controls_.invoke_all("click:1,1 click:18,3 click:6,8");
  // Sorted by y: v0 = (1, 1) red, v1 = (18, 3) green, v2 = (6, 8) blue; v1 lies right of L02.
  const auto x_on = [](double ax, double ay, double bx, double by, double y) {
    return ax + (y - ay) * (bx - ax) / (by - ay);
  };
  const raster::Triangle t = rgb_triangle(1, 1, 18, 3, 6, 8);
  for (int line = 1; line <= 8; ++line) {
    controls_.invoke("step.line+");  // to the end of the next scan line
    const testing::Json state = dump(model_);
    ASSERT_TRUE(state["step_mode"].boolean);
    const testing::Json& values = state["step"]["line"];
    EXPECT_EQ(values["y"].number, line);
    const double x_left = x_on(1, 1, 6, 8, line);
    const double x_right = line < 3 ? x_on(1, 1, 18, 3, line) : x_on(18, 3, 6, 8, line);
    EXPECT_NEAR(values["xL"].number, x_left, 1e-9);
    EXPECT_NEAR(values["xR"].number, x_right, 1e-9);
    EXPECT_EQ(values["edge_left"].string, "L02");
    EXPECT_EQ(values["first"].number, std::ceil(x_left));
    EXPECT_EQ(values["last"].number, std::floor(x_right));
    // R at the first pixel = R_L + (⌈xL⌉ − xL)·ΔR = the affine color there.
    for (std::size_t c = 0; c < 3; ++c) {
      const double start = values["color_L"][c].number + (std::ceil(x_left) - x_left) * values["delta"][c].number;
      EXPECT_NEAR(values["start"][c].number, start, 1e-9);
      EXPECT_NEAR(start, affine_color(t[0], t[1], t[2], int(c), int(std::ceil(x_left)), line), 1e-9) << line;
    }
    // At the line's end the current pixel is ⌊xR⌋, its R the affine color there.
    const testing::Json& pixel = state["step"]["pixel"];
    EXPECT_EQ(pixel["x"].number, std::floor(x_right)) << line;
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(pixel["color"][c].number, affine_color(t[0], t[1], t[2], int(c), int(std::floor(x_right)), line),
                  1e-9);
  }
  EXPECT_EQ(dump(model_)["step"]["done"].number, dump(model_)["step"]["of"].number);
  controls_.invoke("step.start");
  EXPECT_FALSE(dump(model_)["step"].has("line"));
  const testing::Json state = dump(model_);
  EXPECT_EQ(state["frame_buffer"][0].number, 20);
  EXPECT_EQ(state["triangles"][0]["vertices"][1][0].number, 18);
  EXPECT_EQ(state["triangles"][0]["colors"][2][2].number, 255);
}

TEST_F(RasterModelTest, StatusShowsHoverAndTheFittedZoom) {
  controls_.invoke_all("click:0,0 click:19,0 click:0,9");
  model_.hover(0, 0);
  EXPECT_NE(model_.status().find("pixel (0, 0) = 255 0 0"), std::string::npos) << model_.status();
  model_.hover(20, 0);  // outside: no pixel
  EXPECT_EQ(model_.status().find("pixel ("), std::string::npos) << model_.status();
  model_.set_shown_zoom(4);
  EXPECT_NE(model_.status().find("at zoom 8 (4 to fit the window)"), std::string::npos) << model_.status();
  controls_.invoke("step");
  EXPECT_NE(model_.status().find("; step 0 of "), std::string::npos) << model_.status();
}

TEST_F(RasterModelTest, UndoClearRandomAndResize) {
  controls_.invoke_all("click:0,0 click:19,0 click:0,9 click:5,5");
  controls_.invoke("undo");  // the pending click
  EXPECT_EQ(model_.canvas().triangles().size(), 1u);
  controls_.invoke("undo");  // the triangle
  EXPECT_TRUE(model_.canvas().triangles().empty());
  for (int k = 0; k < 50; ++k) controls_.invoke("random");
  for (const raster::Triangle& t : model_.canvas().triangles())
    for (const raster::Vertex& v : t) {
      EXPECT_TRUE(v.x >= 0 && v.x < 20 && v.y >= 0 && v.y < 10) << v.x << "," << v.y;
    }
  controls_.invoke("clear");
  EXPECT_TRUE(model_.canvas().triangles().empty());
  controls_.invoke_all("click:0,0 click:19,0 click:0,9");
  controls_.set("width=10");  // redrawn into the smaller frame buffer, clipped
  EXPECT_EQ(model_.shown_frame().width(), 10);
  EXPECT_EQ(coverage_mismatches(model_.shown_frame(), rgb_triangle(0, 0, 19, 0, 0, 9), 10, 0), 0);
  controls_.invoke_all("zoom-in zoom-in zoom-in");
  EXPECT_EQ(model_.zoom(), RasterModel::kMaxZoom);
}

}  // namespace
}  // namespace cglab
