// What the window remembers between runs: its size, whether the panel is shown,
// the panel's width and which panel sections are open. Kept in settings_folder()/window.conf
// (user_folders.h) as "KEY VALUE" lines, written atomically (core/output_file.h) when the window
// closes. A missing file means the defaults; a corrupt one is ignored with one warning line.
#pragma once

#include <map>
#include <string>

namespace cglab {

struct WindowSettings {
  int width = 1280, height = 720;
  int panel_width = 360;
  bool panel_shown = true;
  std::map<std::string, bool> open_sections;  // "LAB/SECTION" -> open
};

// The settings in `path`; defaults when it is missing; when it cannot be read or parsed, defaults
// and one line "cglab: warning: PATH:LINE: … (ignored)" on stderr.
WindowSettings load_window_settings(const std::string& path);
// Writes atomically, creating the folder; a failure is one warning line, never an exception.
void save_window_settings(const std::string& path, const WindowSettings& settings);
std::string default_window_settings_path();

}  // namespace cglab
