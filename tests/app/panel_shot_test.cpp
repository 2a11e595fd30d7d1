// `cglab shot LAB --panel` (docs/reference.md, "Labs in a window and headless"): the lab's ImGui
// panel docked at the right, the view shrunk to the rest. Checked against a second render: the
// view part of a panel shot is the plain shot of the view's size, pixel for pixel, and the panel
// part is not the view (it holds the panel's widgets and text).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "app/docked_panel.h"
#include "core/image.h"
#include "support/registered_labs.h"
#include "support/run_command.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

struct Size {
  int width, height;
};

class PanelShot : public ::testing::TestWithParam<const char*> {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("cglab-panel-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  Image shot(const std::string& lab, Size size, bool panel, const std::string& extra = "") {
    const fs::path out = dir_ / (lab + std::to_string(size.width) + (panel ? "p" : "") + ".png");
    const auto r = cglab::testing::run_cglab("shot " + lab + " --size " + std::to_string(size.width) + "x" +
                                                 std::to_string(size.height) + (panel ? " --panel" : "") + " " + extra +
                                                 " -o '" + out.string() + "'",
                                             (dir_ / "run").string());
    EXPECT_EQ(r.status, 0) << r.err;
    return read_image(out.string());
  }
};

TEST_P(PanelShot, ViewShrinksToTheRestAndThePanelIsDrawn) {
  const std::string lab = GetParam();
  const std::string input = lab == std::string("raster") ? "--input 'random random random'" : "";
  for (const Size size : {Size{1280, 720}, Size{800, 500}, Size{320, 240}}) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    // The rule in words: 360 pixels, at most 45 % of the width (at 320 pixels: 144, less than the
    // 160 a user may shrink it to — the rule wins, nothing of the panel lies over the view).
    const int panel_width = std::min(360, size.width * 45 / 100);
    EXPECT_EQ(dock_layout(size.width, size.height, true).panel_width, panel_width);
    const int view_width = size.width - panel_width;
    const Image with_panel = shot(lab, size, true, input);
    const Image view_alone = shot(lab, {view_width, size.height}, false, input);
    ASSERT_EQ(with_panel.width, size.width);
    ASSERT_EQ(view_alone.width, view_width);
    int differing = 0;
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < view_width; ++x)
        differing += !std::equal(with_panel.at(x, y), with_panel.at(x, y) + 3, view_alone.at(x, y));
    EXPECT_EQ(differing, 0) << "the view beside the panel is not the lab drawn at the view's size";
    // The panel: many colours (text, widgets, frames), and its title bar across the top.
    std::set<std::uint32_t> colours;
    for (int y = 0; y < size.height; ++y)
      for (int x = view_width; x < size.width; ++x) {
        const std::uint8_t* p = with_panel.at(x, y);
        colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
      }
    EXPECT_GT(colours.size(), size.width < 400 ? 8u : 20u);
  }
}

// Raster and flight draw deterministically and entirely with GL, homework with one glDrawPixels of
// its CPU figure. (The rotations lab labels its helicopters through ImGui, so its labels come with
// the panel; the ray tracer's progressive passes and the particles are compared in their own tests.)
INSTANTIATE_TEST_SUITE_P(Labs, PanelShot, ::testing::Values("raster", "flight", "homework"));

TEST(PanelShotEveryLab, EveryLabRendersItsPanelAtSmallSizes) {
  const fs::path dir = fs::temp_directory_path() / ("cglab-panel-all-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto names = cglab::testing::registered_labs((dir / "labs").string());
  ASSERT_GE(names.size(), 6u);
  for (const std::string& lab : names)
    for (const char* size : {"800x500", "320x240"}) {
      SCOPED_TRACE(lab + " " + size);
      const fs::path out = dir / (lab + size + ".png");
      const auto r = cglab::testing::run_cglab("shot " + lab + " --panel --size " + size + " -o '" + out.string() + "'",
                                               (dir / "run").string());
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_TRUE(fs::is_regular_file(out));
    }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The layout rule at every width from a tiny window to 4K: the panel at most 45 %, the view the
// rest, and the readout overlay inside the view.
TEST(DockLayout, PanelAtMost45PercentAndTheOverlayInsideTheView) {
  for (int width = 64; width <= 3840; width += 7) {
    const DockLayout layout = dock_layout(width, 480, true);
    EXPECT_LE(layout.panel_width * 100, width * 45) << width;
    EXPECT_EQ(layout.view_width + layout.panel_width, width) << width;
    if (layout.view_width > 2 * kOverlayMargin + 40) {
      EXPECT_LE(kOverlayMargin + overlay_width(static_cast<float>(layout.view_width)), layout.view_width) << width;
    }
    EXPECT_EQ(dock_layout(width, 480, false).view_width, width);
  }
}

}  // namespace
}  // namespace cglab
