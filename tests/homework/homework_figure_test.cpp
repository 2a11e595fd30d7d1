// The homework figure against geometry computed here: every panel's triangle
// corners, its normal's tip, the start of the translation arrow and the end of the rotation arc
// lie at the pixels GLM's lookAt (the oracle) and the header's documented layout give for the
// hand-derived answers (homework_expected.h), and have the legend's colors there.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "homework/homework_figure.h"
#include "homework_expected.h"

namespace cglab::homework {
namespace {

using test::Expected;

// The layout of homework_figure.h, with GLM's view matrix: panel k's pixel of world point p, y
// from the bottom.
glm::dvec2 figure_pixel(int panel, int width, int height, const Vec3d& p) {
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(kFigureEye.x, kFigureEye.y, kFigureEye.z), glm::dvec3(0), glm::dvec3(0, 1, 0));
  const glm::dvec4 q = view * glm::dvec4(p.x - kFigureCenter.x, p.y - kFigureCenter.y, p.z - kFigureCenter.z, 0.0);
  const double scale = std::min(width / 3.0, double(height)) / kFigureSpan;
  return {(panel + 0.5) * width / 3.0 + scale * q.x, height / 2.0 + scale * q.y};
}

raster::Rgb8 color_at(const Image& image, glm::dvec2 pixel) {
  const int x = int(std::lround(pixel.x)), y = int(std::lround(pixel.y));
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return {1, 2, 3};  // outside: no legend color
  const std::uint8_t* p = image.at(x, image.height - 1 - y);
  return {p[0], p[1], p[2]};
}

Vec3d centroid(const Points& p) { return (p[0] + p[1] + p[2]) / 3.0; }

class HomeworkFigure : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(HomeworkFigure, DrawsTheStepsWhereTheGeometrySays) {
  const auto [width, height] = GetParam();
  const Image image = draw_figure(solve(), width, height);
  ASSERT_EQ(image.width, width);
  ASSERT_EQ(image.height, height);
  const Expected e;
  const Vec3d n_unit = e.n_unit;
  const Vec3d rotated_n(1, 0, 0);  // Ry(θ)·(1, 0, 2)/√5 with cos θ = 1/√5, sin θ = 2/√5
  const Points shown[3] = {{Vec3d(8, 3, 3), Vec3d(20, 3, -3), Vec3d(8, 12, 3)}, e.translated, e.rotated};
  const Vec3d normals[3] = {n_unit, n_unit, rotated_n};
  for (int panel = 0; panel < 3; ++panel) {
    SCOPED_TRACE("panel " + std::to_string(panel + 1));
    for (const Vec3d& corner : shown[panel])
      EXPECT_EQ(color_at(image, figure_pixel(panel, width, height, corner)), kTriangleColor);
    const Vec3d tip = centroid(shown[panel]) + normals[panel] * kNormalLength;
    EXPECT_EQ(color_at(image, figure_pixel(panel, width, height, tip)), kNormalColor);
  }
  // Panel 2: the arrow −P1 starts at P1, the triangle before it is gray at P0 and P2.
  EXPECT_EQ(color_at(image, figure_pixel(1, width, height, Vec3d(20, 3, -3))), kTranslationColor);
  EXPECT_EQ(color_at(image, figure_pixel(1, width, height, Vec3d(8, 3, 3))), kEarlierColor);
  EXPECT_EQ(color_at(image, figure_pixel(1, width, height, Vec3d(8, 12, 3))), kEarlierColor);
  // Panel 3: the turn ends on the +z axis at half |P0'| = 3√5, and P0' is gray where it was.
  EXPECT_EQ(color_at(image, figure_pixel(2, width, height, Vec3d(0, 0, 3 * test::r5))), kRotationColor);
  EXPECT_EQ(color_at(image, figure_pixel(2, width, height, e.translated[0])), kEarlierColor);
  // The corners of the image are background.
  EXPECT_EQ(color_at(image, {width - 1.0, 0.0}), kBackground);
  EXPECT_EQ(color_at(image, {width / 3.0 - 2, height - 1.0}), kBackground);
}

INSTANTIATE_TEST_SUITE_P(Sizes, HomeworkFigure,
                         ::testing::Values(std::pair{kFigureWidth, kFigureHeight}, std::pair{900, 500},
                                           std::pair{360, 120}));

// The normal drawn is the one toward the reader: it has a positive z, and in the figure's view its
// tip is nearer the viewer than the triangle's centroid.
TEST(HomeworkFigureView, TheDrawnNormalComesTowardTheViewer) {
  const Expected e;
  EXPECT_GT(e.n.z, 0);
  const glm::dvec3 eye = glm::normalize(glm::dvec3(kFigureEye.x, kFigureEye.y, kFigureEye.z));
  EXPECT_GT(glm::dot(eye, glm::dvec3(e.n_unit.x, e.n_unit.y, e.n_unit.z)), 0.3);
  EXPECT_GT(eye.z, 0);  // the view is from the reader's side
}

TEST(HomeworkFigureView, RefusesASizeTooSmall) {
  EXPECT_THROW(draw_figure(solve(), kFigureMinWidth - 1, 100), Error);
  EXPECT_THROW(draw_figure(solve(), 300, kFigureMinHeight - 1), Error);
  EXPECT_NO_THROW(draw_figure(solve(), kFigureMinWidth, kFigureMinHeight));
}

}  // namespace
}  // namespace cglab::homework

namespace cglab::homework {
namespace {

// FigureOptions (the homework lab's switches): one step alone fills the image, a tall image stacks
// the three panels in rows, and the normals and axes are drawn only when asked for — each checked
// at pixels the documented layout gives, computed here with GLM.
glm::dvec2 slot_pixel(int slot, int count, bool columns, double w, double h, const Vec3d& p) {
  const double slot_w = columns ? w / count : w, slot_h = columns ? h : h / count;
  const double cx = columns ? (slot + 0.5) * slot_w : w / 2, cy = columns ? h / 2 : h - (slot + 0.5) * slot_h;
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(kFigureEye.x, kFigureEye.y, kFigureEye.z), glm::dvec3(0), glm::dvec3(0, 1, 0));
  const glm::dvec4 q = view * glm::dvec4(p.x - kFigureCenter.x, p.y - kFigureCenter.y, p.z - kFigureCenter.z, 0.0);
  const double scale = std::min(slot_w, slot_h) / kFigureSpan;
  return {cx + scale * q.x, cy + scale * q.y};
}

TEST(HomeworkFigureOptions, OneStepAloneFillsTheImage) {
  const Expected e;
  FigureOptions options;
  options.step = 2;
  const Image image = draw_figure(solve(), 600, 400, options);
  for (const Vec3d& corner : e.rotated)
    EXPECT_EQ(color_at(image, slot_pixel(0, 1, true, 600, 400, corner)), kTriangleColor);
  EXPECT_EQ(color_at(image, slot_pixel(0, 1, true, 600, 400, e.translated[2])), kEarlierColor);
  EXPECT_EQ(color_at(image, slot_pixel(0, 1, true, 600, 400, Vec3d(0, 0, 3 * test::r5))), kRotationColor);
  options.step = 3;
  EXPECT_THROW(draw_figure(solve(), 600, 400, options), Error);
}

TEST(HomeworkFigureOptions, ATallImageStacksThePanelsInRows) {
  const Expected e;
  const Points shown[3] = {{Vec3d(8, 3, 3), Vec3d(20, 3, -3), Vec3d(8, 12, 3)}, e.translated, e.rotated};
  const Image image = draw_figure(solve(), 300, 800);  // columns: 100 px a panel, rows: 266
  for (int panel = 0; panel < 3; ++panel)
    for (const Vec3d& corner : shown[panel])
      EXPECT_EQ(color_at(image, slot_pixel(panel, 3, false, 300, 800, corner)), kTriangleColor) << panel;
}

TEST(HomeworkFigureOptions, NormalsAndAxesOnlyWhenAsked) {
  const Expected e;
  const Vec3d tip = (Vec3d(8, 3, 3) + Vec3d(20, 3, -3) + Vec3d(8, 12, 3)) / 3.0 + e.n_unit * kNormalLength;
  const Vec3d y_axis_end(0, kAxisLength - 1, 0);
  FigureOptions options;
  options.step = 0;
  const Image both = draw_figure(solve(), 500, 500, options);
  EXPECT_EQ(color_at(both, slot_pixel(0, 1, true, 500, 500, tip)), kNormalColor);
  EXPECT_EQ(color_at(both, slot_pixel(0, 1, true, 500, 500, y_axis_end)), kAxisColors[1]);
  options.normals = options.axes = false;
  const Image neither = draw_figure(solve(), 500, 500, options);
  EXPECT_EQ(color_at(neither, slot_pixel(0, 1, true, 500, 500, tip)), kBackground);
  EXPECT_EQ(color_at(neither, slot_pixel(0, 1, true, 500, 500, y_axis_end)), kBackground);
}

}  // namespace
}  // namespace cglab::homework
