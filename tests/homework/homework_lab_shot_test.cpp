// The homework lab's picture: `cglab shot homework` at 320x240, 800x500 and
// 1280x720, with and without the docked panel, all three steps or one alone. Each triangle the
// step shows has the triangle's colour at its corners' pixels, computed here from GLM's lookAt and
// the layout homework_figure.h documents (slots in columns or rows, whichever is larger), inside
// the view dock_layout leaves beside the panel; the panel's own pixels are not the figure's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "app/docked_panel.h"
#include "core/image.h"
#include "homework/homework_figure.h"
#include "homework_expected.h"
#include "support/run_command.h"

namespace cglab::homework {
namespace {

namespace fs = std::filesystem;

struct Case {
  int width, height;
  bool panel;
  const char* input;  // "" (all three steps) or the action showing one
  int step;           // −1: all three
};

// Window pixel (y from the bottom) of world point p in slot `slot` of `count`, in a view of w × h.
glm::dvec2 expected_pixel(int slot, int count, double w, double h, const Vec3d& p) {
  const bool columns = std::min(w / count, h) >= std::min(w, h / count);
  const double slot_w = columns ? w / count : w, slot_h = columns ? h : h / count;
  const double cx = columns ? (slot + 0.5) * slot_w : w / 2;
  const double cy = columns ? h / 2 : h - (slot + 0.5) * slot_h;
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(kFigureEye.x, kFigureEye.y, kFigureEye.z), glm::dvec3(0), glm::dvec3(0, 1, 0));
  const glm::dvec4 q = view * glm::dvec4(p.x - kFigureCenter.x, p.y - kFigureCenter.y, p.z - kFigureCenter.z, 0.0);
  const double scale = std::min(slot_w, slot_h) / kFigureSpan;
  return {cx + scale * q.x, cy + scale * q.y};
}

raster::Rgb8 color_at(const Image& image, glm::dvec2 pixel) {
  const int x = int(std::lround(pixel.x)), y = int(std::lround(pixel.y));
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return {1, 2, 3};
  const std::uint8_t* p = image.at(x, image.height - 1 - y);
  return {p[0], p[1], p[2]};
}

// "320x240 panel rotated" in test names and failures.
std::string case_name(const Case& c) {
  const char* steps[] = {"All", "Triangle", "Translated", "Rotated"};
  return "W" + std::to_string(c.width) + "H" + std::to_string(c.height) + (c.panel ? "Panel" : "") + steps[c.step + 1];
}
void PrintTo(const Case& c, std::ostream* os) { *os << case_name(c); }

class HomeworkLabShot : public ::testing::TestWithParam<Case> {};

TEST_P(HomeworkLabShot, ShowsTheStepsTrianglesWhereTheGeometrySays) {
  const Case c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("cglab-homework-shot-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string size = std::to_string(c.width) + "x" + std::to_string(c.height);
  const fs::path out = dir / (size + (c.panel ? "-panel" : "") + std::to_string(c.step) + ".png");
  std::string arguments = "shot homework --size " + size + (c.panel ? " --panel" : "");
  if (*c.input) arguments += std::string(" --input ") + c.input;
  const auto r = cglab::testing::run_cglab(arguments + " -o '" + out.string() + "'", (dir / "run").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Image image = read_image(out.string());
  ASSERT_EQ(image.width, c.width);
  ASSERT_EQ(image.height, c.height);
  const DockLayout layout = dock_layout(c.width, c.height, c.panel);
  const test::Expected e;
  const Points triangles[3] = {{Vec3d(8, 3, 3), Vec3d(20, 3, -3), Vec3d(8, 12, 3)}, e.translated, e.rotated};
  const int count = c.step < 0 ? 3 : 1;
  for (int slot = 0; slot < count; ++slot) {
    const int panel = c.step < 0 ? slot : c.step;
    SCOPED_TRACE("panel " + std::to_string(panel + 1));
    for (const Vec3d& corner : triangles[panel]) {
      const glm::dvec2 at = expected_pixel(slot, count, layout.view_width, layout.view_height, corner);
      EXPECT_LT(at.x, layout.view_width) << "the figure stays in the view";
      EXPECT_EQ(color_at(image, at), kTriangleColor) << at.x << ", " << at.y;
    }
  }
  // A step alone: the earlier triangle of that step is gray where the step's geometry puts it.
  if (c.step == 2) {
    EXPECT_EQ(color_at(image, expected_pixel(0, 1, layout.view_width, layout.view_height, e.translated[2])),
              kEarlierColor);
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Sizes, HomeworkLabShot,
                         ::testing::Values(Case{320, 240, false, "", -1}, Case{320, 240, true, "", -1},
                                           Case{320, 240, false, "show.rotated", 2},
                                           Case{320, 240, true, "show.triangle", 0}, Case{800, 500, false, "", -1},
                                           Case{800, 500, true, "show.rotated", 2}, Case{1280, 720, false, "", -1},
                                           Case{1280, 720, true, "", -1}, Case{1280, 720, false, "show.translated", 1}),
                         [](const ::testing::TestParamInfo<Case>& info) { return case_name(info.param); });

}  // namespace
}  // namespace cglab::homework
