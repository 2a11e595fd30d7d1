// What the window remembers between runs: its size, whether the panel is shown,
// the panel's width and which panel sections are open. Kept in settings_folder()/window.conf
// (user_folders.h) as "KEY VALUE" lines, written atomically (core/output_file.h) when the window
// closes. window.conf is a file cglab opens on its own (docs/hardening.md "Files cglab opens on its
// own"): read and written only as a regular file (a FIFO there is refused, never waited on), in a
// folder that is the user's alone (core/private_folder.h).
//
// The file is the user's too: a line cglab does not know (a newer version's key, a typo) is kept
// and skipped with one warning, a bad value skips only its line, and a save merges the new values
// into the file as it is then — its other lines and its comments stay where they are.
#pragma once

#include <map>
#include <string>

namespace cglab {

// The largest window side: `gui --size` and window.conf alike; the memory budget may allow less
// (core/memory_budget.h).
constexpr int kMaxWindowSide = 8192;

struct WindowSettings {
  int width = 1280, height = 720;
  int panel_width = 360;
  bool panel_shown = true;
  std::map<std::string, bool> open_sections;  // "LAB/SECTION" -> open
};

// The settings in `path`; defaults when it is missing. A line that cannot be used is skipped and
// the first one is named in one warning ("cglab: warning: PATH:LINE: …"); a file that cannot be
// read at all (not a regular file, too large) means the defaults and one warning. The size is
// clamped to kMaxWindowSide and to the memory budget.
WindowSettings load_window_settings(const std::string& path);
// Merges `settings` into the file at `path` as it is now (see above) and writes it atomically,
// creating its folder (private); a failure is one warning line, never an exception.
void save_window_settings(const std::string& path, const WindowSettings& settings);
// settings_folder()/window.conf; empty when there is no home to keep it in (then none is kept).
std::string default_window_settings_path();

// `width` × `height` scaled down (keeping the aspect) to fit kMaxWindowSide and the memory budget.
void fit_window_size(int& width, int& height);

}  // namespace cglab
