// The page's files (README "In the browser"): what the window reads from and writes to the
// user's disk goes through the browser instead. Open… (scene, curve, particle config) asks the
// browser's file picker; index.html writes the chosen file into the page's file system, in the
// folder the window's chooser calls the user's (core/user_folders.h), and hands its path back, and
// the shell then runs the lab's file action on it — the same action, validation and messages as
// the window. Save As…, Save image (Ctrl+S) and the screenshot (F12) are written as the window
// writes them and offered to the user as the browser's download.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/controls.h"

namespace cglab::web {

// Offers `bytes` as a download named `name` (index.html's Module.cglabDownload).
void download(const std::string& name, std::string_view bytes, const std::string& mime);

// A file the user chose in the browser's picker for a file action, now at `path` in the page's
// file system; `lab` is the lab shown when the picker was opened.
struct ChosenFile {
  std::string lab, action, path;
};
// Opens the browser's picker for the file action `action` of lab `lab`, listing its extensions.
void pick_file(const std::string& lab, const Action& action);
// The files chosen since the last call (index.html calls cglab_web_file_chosen as each arrives).
std::vector<ChosenFile> take_chosen_files();

// The page's stand-in for the window's chooser (labs/panel.h, set_file_chooser_handler): an Open…
// opens the browser's picker; a Save As… runs the action on a file of the user's folder named
// after the lab and the action and downloads it. Returns the message to show ("" for a picker
// opened), an error's own message when the action refused.
std::string handle_file_action(const std::string& lab, Controls& controls, const Action& action);

// "cglab-LAB-YYYYMMDD-HHMMSS.png", the window's name for a saved image or a screenshot.
std::string picture_name(const std::string& lab);

}  // namespace cglab::web
