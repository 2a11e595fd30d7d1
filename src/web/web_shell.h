// The interactive page: the launcher and whichever lab is open on the page's
// canvas, driven by Emscripten's main loop instead of the desktop's blocking frame loop. The same
// Controls as everywhere drive it: the docked ImGui panel (app/docked_panel.h), the lab's keys,
// and the URL's set= / input= applied when the lab opens.
#pragma once

#include <string>
#include <vector>

namespace cglab::web {

struct PageOptions {
  std::string lab;                 // empty: start in the launcher
  std::vector<std::string> set;    // KEY=VALUE, applied in order when the lab opens
  std::vector<std::string> input;  // action lists, after the set= assignments
  int width = 1280, height = 720;
};

// Opens the canvas window and hands the frame loop to the browser; returns at once.
void start_web_shell(const PageOptions& options);

}  // namespace cglab::web
