// The interactive shell: one resizable window holding the launcher and whichever lab is open,
// Dear ImGui panels generated from the lab's controls, global keys (F1/? help, F12 screenshot,
// Esc back to the launcher), an FPS / frame-time readout, and input record/replay.
#pragma once

#include <string>
#include <vector>

#include "app/lab_session.h"

namespace cglab {

struct ShellOptions {
  std::string initial_lab;          // empty: start in the launcher
  std::vector<std::string> set;     // --set KEY=VALUE for the initial lab
  std::vector<std::string> input;   // --input lists for the initial lab
  std::vector<ReplayEvent> replay;  // --replay events, by frame
  std::string record_path;          // --record FILE: each event written as it happens
  long long max_frames = 0;         // --frames N: close after N frames (tests); 0 = run until closed
  std::string screenshot_path;      // --screenshot FILE: written after the last frame
  int width = 1280, height = 720;
};

int run_window_shell(const ShellOptions& options);

// Renders every built lab headlessly into directory/<lab>.png; returns the paths written.
std::vector<std::string> render_gallery(const std::string& directory, int width, int height);

}  // namespace cglab
