// The lab's ImGui panel docked at the right edge of the window, the lab's view in the rest
// (docs/architecture.md): one layout rule and one panel drawing for the window and for `cglab shot --panel`, so a
// headless shot shows exactly what a student sees, panel included.
#pragma once

#include <deque>
#include <string>

#include "app/lab_session.h"
#include "labs/lab_model.h"
#include "labs/lab_view.h"

namespace cglab {

struct DockLayout {
  int view_width = 0, view_height = 0;  // the lab draws into (0, 0) … (view_width, view_height)
  int panel_width = 0;                  // 0: no panel
};

inline constexpr int kDefaultPanelWidth = 360;
inline constexpr int kPanelMinWidth = 160;

// The panel takes `preferred_width` pixels, but never more than 45 % of the window, so the view
// keeps most of a small window, nor less than kPanelMinWidth (unless that is more than the 45 %);
// hidden, the view fills the window. The window keeps the panel's share of its width as it is
// resized (app/lab_shell.h).
DockLayout dock_layout(int width, int height, bool panel_shown, int preferred_width = kDefaultPanelWidth);

// The window's readout overlay (fps, status, messages) sits kOverlayMargin from the view's corner
// and is at most overlay_width(view_width) wide, so it never reaches under the panel.
inline constexpr float kOverlayMargin = 10;
float overlay_width(float view_width);

// What the panel's menu bar asked of the window this frame (each menu item shows its shortcut).
struct PanelMenu {
  bool save_image = false, record_video = false, screenshot = false, toggle_panel = false, help = false,
       launcher = false, quit = false;
};

// Draws the docked panel (an ImGui window between NewFrame and Render): a menu bar (File: Save
// image, Record video, Screenshot, Back to the launcher, Quit; View: Panel, Help), the controls generated from
// the model's declaration, then the view's own widgets. Returns the panel's width after any resize
// by the user; an exception from a widget becomes *message; the menu's choices go to *menu (if given).
int draw_docked_panel(LabModel& model, LabView& view, const std::string& title, int width, int height, int panel_width,
                      std::string* message, PanelMenu* menu = nullptr);

// Replayed mouse events over the panel, fed to ImGui frame by frame (before ImGui::NewFrame): the
// pointer's position and left button. A press and its release never reach ImGui in the same
// frame (ImGui 1.86 would see no click), so a release recorded in its press's frame waits one.
class PanelPointer {
 public:
  void push(const PanelMouse& mouse) { queue_.push_back(mouse); }
  // Sets io.MousePos and io.MouseDown[0] from this frame's events; nothing until the first event.
  void feed();

 private:
  std::deque<PanelMouse> queue_;
  float x_ = 0, y_ = 0;
  bool down_ = false, active_ = false;
};

#ifndef __EMSCRIPTEN__  // the browser has no `shot --panel` (its panel is the page's own ImGui)
// Dear ImGui on the current GL context with no window system (the EGL pbuffer): its OpenGL2
// renderer and no input, for `shot --panel`. One per process at a time.
class HeadlessImGui {
 public:
  HeadlessImGui();
  ~HeadlessImGui();
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
  // Builds one ImGui frame of the given size with `build` and renders it into the current context.
  // The first call builds a frame it discards, so that layout settles as it does in a window after
  // its first frame.
  // `pointer` (may be null) feeds replayed panel clicks into the frame that is drawn.
  template <typename Build> void render(int width, int height, Build&& build, PanelPointer* pointer = nullptr) {
    for (int pass = warmed_up_ ? 1 : 0; pass < 2; ++pass) {
      begin(width, height, pass == 1 ? pointer : nullptr);
      build();
      end(pass == 1);
    }
    warmed_up_ = true;
  }

 private:
  void begin(int width, int height, PanelPointer* pointer);
  void end(bool draw);
  bool warmed_up_ = false;
};
#endif

}  // namespace cglab
