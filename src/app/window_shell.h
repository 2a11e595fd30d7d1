// The interactive shell: one resizable window holding the launcher and whichever lab is open (each
// lab opened stays alive until the window closes, so reopening it finds it as it was left), the
// Dear ImGui panel generated from the lab's controls docked beside its view, global keys (F1/?
// help, F2 panel, Ctrl+S save the view, F12 screenshot, Esc back to the launcher, Ctrl+Q quit), a
// work-time readout, input record/replay (panel clicks included), and the window's size and
// panel layout remembered between runs (window_settings.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/lab_session.h"

namespace cglab {

struct ShellOptions {
  std::string initial_lab;          // empty: start in the launcher
  std::vector<std::string> set;     // --set KEY=VALUE for the initial lab
  std::vector<std::string> input;   // --input lists for the initial lab
  std::vector<ReplayEvent> replay;  // --replay events, by frame, validated (lab_session.h)
  std::string replay_path;          // the file they came from, for FILE:LINE
  std::string record_path;          // --record FILE: each event written as it happens
  long long max_frames = 0;         // --frames N: close after N frames (tests); 0 = run until closed
  std::string screenshot_path;      // --screenshot FILE: written after the last frame
  std::string inspect_path;         // --inspect FILE: the lab's state (its dump's JSON) at exit
  bool fixed_step = false;          // --fixed-step: 1/60 s a frame and offline work, as `shot` does
  bool show_about = false;          // --show-about: the F1 help open on its About tab
  int width = 1280, height = 720;
  bool size_given = false;  // --size: else the size the window had when last closed (window_settings.h)
  // What the initial lab is made with (--student LIB.so); none: app_lab_context().
  std::optional<LabContext> initial_context;
};

int run_window_shell(const ShellOptions& options);

// Renders every built lab headlessly into directory/<lab>.png; returns the paths written.
std::vector<std::string> render_gallery(const std::string& directory, int width, int height);

}  // namespace cglab
