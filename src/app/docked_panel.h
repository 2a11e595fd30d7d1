// The lab's ImGui panel docked at the right edge of the window, the lab's view in the rest (issue
// 16): one layout rule and one panel drawing for the window and for `cglab shot --panel`, so a
// headless shot shows exactly what a student sees, panel included.
#pragma once

#include <string>

#include "labs/lab.h"

namespace cglab {

struct DockLayout {
  int view_width = 0, view_height = 0;  // the lab draws into (0, 0) … (view_width, view_height)
  int panel_width = 0;                  // 0: no panel
};

inline constexpr int kDefaultPanelWidth = 360;

// The panel takes `preferred_width` pixels, but never more than 45 % of the window, so the view
// keeps most of a small window; hidden, the view fills the window.
DockLayout dock_layout(int width, int height, bool panel_shown, int preferred_width = kDefaultPanelWidth);

// Draws the docked panel (an ImGui window between NewFrame and Render): the controls generated
// from the lab's declaration, then the lab's own widgets. Returns the panel's width after any
// resize by the user; an exception from a widget becomes *message.
int draw_docked_panel(Lab& lab, const std::string& title, int width, int height, int panel_width, std::string* message);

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
  template <typename Build> void render(int width, int height, Build&& build) {
    for (int pass = warmed_up_ ? 1 : 0; pass < 2; ++pass) {
      begin(width, height);
      build();
      end(pass == 1);
    }
    warmed_up_ = true;
  }

 private:
  void begin(int width, int height);
  void end(bool draw);
  bool warmed_up_ = false;
};
#endif

}  // namespace cglab
