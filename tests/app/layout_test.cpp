// The window's layout at any size (docs/controls-window.md, "Layout"): the shell the window runs
// (app/lab_shell.h, LabShell) drawn headlessly at 400×300 … 1920×1080 for every lab, with and
// without its teaching windows, and in the launcher. From Dear ImGui's own record of each frame —
// every window's rectangle, and the union of the rectangles of the items drawn in it — the test
// asserts that no two of the overlay, the panel, the teaching windows and the launcher's list
// overlap, that each lies inside the window, and that no window's items reach past its visible
// part where it cannot scroll (a label cut off, as "…left or on it of" was).
#define IMGUI_DEFINE_MATH_OPERATORS  // ImVec2 arithmetic, for the rectangles
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cctype>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_about.h"
#include "app/lab_registry.h"
#include "app/lab_shell.h"
#include "gl/headless_context.h"
#include "labs/ui_fonts.h"

namespace cglab {
namespace {

struct Size {
  int width, height;
};
constexpr Size kSizes[] = {{400, 300}, {800, 500}, {1280, 720}, {1600, 1000}, {1920, 1080}};

// A lab opened with `input` (its teaching windows), or the launcher (lab empty).
struct Case {
  std::string lab, input;
  std::vector<std::string> windows;  // the teaching windows the input opens
};

void PrintTo(const Case& c, std::ostream* out) { *out << (c.lab.empty() ? "launcher" : c.lab) << " " << c.input; }

std::vector<Case> cases() {
  std::vector<Case> all{{"", "", {}}};
  // The particles paused once there are some (a still frame, so that auto-sized windows settle).
  for (const LabInfo& info : labs())
    all.push_back({info.name, info.name == std::string("particles") ? "pause" : "", {}});
  all.push_back({"flight", "view.stack.toggle", {"Matrix stack (k)"}});
  all.push_back({"flight", "view.camera.toggle", {"Follow camera"}});
  all.push_back({"flight", "view.stack.toggle view.camera.toggle", {"Matrix stack (k)", "Follow camera"}});
  all.push_back({"particles", "inspect.pick pause", {"Particles: why"}});
  all.push_back({"particles", "inspect.pick curve.explain pause", {"Particles: why"}});
  return all;
}

struct Box {
  std::string name;
  ImRect rect;
};

std::string describe(const ImRect& r) {
  std::ostringstream text;
  text << "(" << r.Min.x << ", " << r.Min.y << ")-(" << r.Max.x << ", " << r.Max.y << ")";
  return text.str();
}

class WindowLayout : public ::testing::TestWithParam<Case> {
 protected:
  gl::HeadlessContext surface_{1920, 1080};
  void SetUp() override {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    install_ui_fonts(1.0f);
    unsigned char* pixels;
    int width, height;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);  // no renderer: the atlas on the CPU
  }
  void TearDown() override {
    shell_.reset();  // its labs' teardown, with the GL context current
    ImGui::DestroyContext();
  }

  void frame(Size size) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(size.width), static_cast<float>(size.height));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    shell_->frame(1.0 / 60.0, size.width, size.height);
    ImGui::Render();
  }

  std::optional<LabShell> shell_;
};

// The top-level windows of the frame just drawn (not tooltips, popups or ImGui's fallback window).
std::vector<ImGuiWindow*> shown_windows(bool children) {
  std::vector<ImGuiWindow*> shown;
  for (ImGuiWindow* w : GImGui->Windows) {
    if (!w->Active || w->Hidden || w->IsFallbackWindow) continue;
    if (w->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup)) continue;
    if (!children && (w->Flags & ImGuiWindowFlags_ChildWindow)) continue;
    shown.push_back(w);
  }
  return shown;
}

TEST_P(WindowLayout, NothingOverlapsAndNoLabelIsCut) {
  const Case& c = GetParam();
  ShellPlatform platform;
  platform.time = [] { return 0.0; };
  platform.quit = [] {};
  platform.about = [](std::string_view lab) { return lab_about(lab); };
  // Opened at the window's first size, as the app opens it; then resized through the others.
  shell_.emplace(std::move(platform), true, kDefaultPanelWidth);
  if (!c.lab.empty()) {
    LabHost& host = shell_->open_lab(c.lab);
    host.set_offline(true);
    for (int i = 0; i < 30; ++i) frame({1280, 720});  // particles to inspect
    if (!c.input.empty()) host.controls().invoke_all(c.input);
  }
  for (int i = 0; i < 3; ++i) frame({1280, 720});
  const float first_panel = static_cast<float>(dock_layout(1280, 720, true).panel_width) / 1280;
  for (const Size size : kSizes) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    for (int i = 0; i < 4; ++i) frame(size);  // auto-sized windows settle over a few frames
    const ImRect display(0, 0, static_cast<float>(size.width), static_cast<float>(size.height));
    std::vector<Box> boxes;
    const std::string panel_title = c.lab.empty() ? "" : find_lab(c.lab)->title;
    for (ImGuiWindow* w : shown_windows(false)) boxes.push_back({w->Name, w->Rect()});
    // Which windows are there: the overlay, the lab's panel or the launcher, the teaching windows.
    std::vector<std::string> expected{"##stats"};
    expected.push_back(c.lab.empty() ? "cglab - a computer-graphics lab" : panel_title);
    expected.insert(expected.end(), c.windows.begin(), c.windows.end());
    for (const std::string& name : expected) {
      const bool found = std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) { return b.name == name; });
      EXPECT_TRUE(found) << name << " is not shown";
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const ImRect& r = boxes[i].rect;
      EXPECT_TRUE(display.Contains(ImRect(r.Min + ImVec2(0.5f, 0.5f), r.Max - ImVec2(0.5f, 0.5f))))
          << boxes[i].name << " " << describe(r) << " reaches out of the window";
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        ImRect overlap = r;
        overlap.ClipWithFull(boxes[j].rect);
        EXPECT_FALSE(overlap.GetWidth() > 0.5f && overlap.GetHeight() > 0.5f)
            << boxes[i].name << " " << describe(r) << " overlaps " << boxes[j].name << " " << describe(boxes[j].rect);
      }
    }
    // The panel keeps its share of the width (within its 160-pixel minimum and 45 % maximum).
    if (!c.lab.empty()) {
      const auto panel = std::find_if(boxes.begin(), boxes.end(), [&](const Box& b) { return b.name == panel_title; });
      ASSERT_NE(panel, boxes.end());
      const float share = std::clamp(first_panel * static_cast<float>(size.width), std::min(160.0f, size.width * 0.45f),
                                     size.width * 0.45f);
      EXPECT_NEAR(panel->rect.GetWidth(), share, 1.5f);
    }
    // No label cut: the union of each window's item rectangles (child windows too) fits in what the
    // window shows, except along an axis where it has a scrollbar to reach the rest — and the
    // overlay, the panel and the launcher fit their width outright (their lines wrap); only a
    // teaching window's or a child's matrices may scroll sideways.
    for (ImGuiWindow* w : shown_windows(true)) {
      const ImVec2 items = w->DC.CursorMaxPos - w->DC.CursorStartPos + w->WindowPadding * 2.0f;
      const ImVec2 shown = w->InnerRect.GetSize();
      const bool teaching = std::find(c.windows.begin(), c.windows.end(), w->RootWindow->Name) != c.windows.end();
      if (!w->ScrollbarX || !(teaching || (w->Flags & ImGuiWindowFlags_ChildWindow))) {
        EXPECT_LE(items.x, shown.x + 1.0f) << w->Name << ": items " << items.x << " wide in " << shown.x;
      }
      if (!w->ScrollbarY) {
        EXPECT_LE(items.y, shown.y + 1.0f) << w->Name << ": items " << items.y << " high in " << shown.y;
      }
    }
  }
  // The overlay is one line when the view is small.
  for (int i = 0; i < 4; ++i) frame({400, 300});
  for (ImGuiWindow* w : shown_windows(false))
    if (std::string(w->Name) == "##stats") {
      EXPECT_LE(w->Size.y, ImGui::GetTextLineHeightWithSpacing() + 2 * w->WindowPadding.y + 1.0f);
    }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.lab.empty() ? "launcher" : info.param.lab;
  for (const char ch : info.param.input) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryLabAndTeachingWindow, WindowLayout, ::testing::ValuesIn(cases()), case_name);

}  // namespace
}  // namespace cglab
