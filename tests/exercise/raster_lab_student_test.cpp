// The raster lab with a student's library (docs/exercises.md): the student view draws with the
// student's scan_convert_triangle, the difference view colours what differs, the first
// divergence is the scan line and pixel the spec's rule puts elsewhere, and a library that hangs
// or crashes leaves the lab running on cglab's own scan conversion, saying so.
#include <gtest/gtest.h>

#include <string>

#include "labs/raster/model/raster_model.h"
#include "student_context.h"

namespace cglab {
namespace {

TEST(RasterLabStudent, ACorrectStudentDrawsWhatTheRuleDraws) {
  RasterModel model(student_context("libstudent_raster_0.so"));
  model.controls().invoke_all("random random random random");
  model.update(0);
  EXPECT_FALSE(model.divergence());
  EXPECT_EQ(model.student_compared(), 4u);
  ASSERT_EQ(model.student_notes().size(), 1u);
  EXPECT_EQ(model.student_notes()[0], "scan_convert_triangle: yours");
  const raster::FrameBuffer shown = model.shown_frame(), reference = model.canvas().frame();
  for (int y = 0; y < shown.height(); ++y)
    for (int x = 0; x < shown.width(); ++x)
      for (std::size_t c = 0; c < 3; ++c)
        ASSERT_LE(std::abs(int(shown.pixel(x, y)[c]) - int(reference.pixel(x, y)[c])), 1) << x << "," << y;
}

TEST(RasterLabStudent, FloorForCeilIsMarkedWhereTheRulesFirstPixelIs) {
  RasterModel model(student_context("libstudent_raster_1.so"));
  model.controls().set("view=difference");
  model.controls().invoke_all("click:6,4 click:72,22 click:28,55");
  // Line y = 5 meets L02, from (6, 4) to (28, 55), at xL = 6 + 22/51: the rule's first pixel is 7,
  // floor gives 6 — the pixel only the student's code sets.
  ASSERT_TRUE(model.divergence());
  EXPECT_EQ(model.divergence()->triangle, 0u);
  EXPECT_EQ(model.divergence()->at.x, 6);
  EXPECT_EQ(model.divergence()->at.y, 5);
  EXPECT_NE(model.divergence()->at.message.find(
                "scan line y=5 covers x=6..9, the rule gives 7..9: ceil(xL)=ceil(6.43137255)=7"),
            std::string::npos)
      << model.divergence()->at.message;
  const raster::FrameBuffer difference = model.shown_frame();
  EXPECT_EQ(difference.pixel(6, 5), (raster::Rgb8{40, 255, 40}));    // only the student's code
  EXPECT_EQ(difference.pixel(4, 3), (raster::Rgb8{255, 255, 255}));  // the ring around it
  EXPECT_NE(model.status().find("triangle 1: scan line y=5"), std::string::npos) << model.status();
  EXPECT_NE(inspected_json(model).find("\"divergence\":{\"triangle\":0,\"x\":6,\"y\":5"), std::string::npos)
      << inspected_json(model);
  model.controls().set("view=reference");
  EXPECT_EQ(model.shown_frame().pixel(6, 5), model.canvas().frame().pixel(6, 5));
}

TEST(RasterLabStudent, AHangingOrCrashingLibraryLeavesTheLabOnTheReference) {
  for (const char* library : {"libstudent_misbehaving_2.so", "libstudent_misbehaving_1.so"}) {
    RasterModel model(student_context(library));
    model.controls().invoke_all("random random");
    ASSERT_EQ(model.student_notes().size(), 1u);
    EXPECT_NE(model.student_notes()[0].find("cglab's (yours "), std::string::npos) << model.student_notes()[0];
    EXPECT_EQ(model.student_compared(), 0u);
    const raster::FrameBuffer shown = model.shown_frame(), reference = model.canvas().frame();
    for (int y = 0; y < shown.height(); ++y)
      for (int x = 0; x < shown.width(); ++x) ASSERT_EQ(shown.pixel(x, y), reference.pixel(x, y));
  }
}

}  // namespace
}  // namespace cglab
