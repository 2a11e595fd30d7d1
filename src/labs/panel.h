// The ImGui panel generated from a lab's Controls: one widget per parameter
// with a readable label (booleans as checkboxes, choices as combos, wide integer ranges on a log
// slider, inactive rows hidden), one button per action — a +/- pair as one row of arrow buttons —
// each with a tooltip giving its help and its key, the file actions as Open…/Save As… buttons of
// a small built-in file chooser, and a reset button. Labs add their own widgets in LabView::panel().
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/controls.h"
#include "core/data_paths.h"

namespace cglab {

// The generated panel of `controls`; its file chooser offers the shipped files of `paths` (the
// lab's LabContext::paths).
void draw_controls_panel(Controls& controls, const DataPaths& paths);
// Key names as Action::key spells them, for the help overlay and buttons' tooltips.
void draw_key_help(const Controls& controls);
// A collapsing header that is a boolean parameter's switch: open exactly while `shown`, and a
// click invokes the `toggle` action (so the key, --set, a recording and the panel are one switch).
// Returns whether it is open.
bool parameter_header(Controls& controls, const char* title, bool shown, const char* toggle);

// Panel sections (collapsing headers, tree nodes) remembered across runs: the window points this
// at its settings (window_settings.h), keyed "SCOPE/LABEL", the scope being the lab shown. Null:
// sections open as declared and nothing is remembered.
void set_panel_memory(std::map<std::string, bool>* open_sections);
void set_panel_scope(const std::string& scope);
// ImGui::CollapsingHeader / ImGui::TreeNode that remember whether they are open. Labs may use them
// for their own sections.
bool panel_section(const char* label, bool default_open = true);
bool panel_tree(const char* label);

// Where the panel drew each of its buttons, for scripted clicks (`cglab shot --panel-items`):
// "ACTION" for an action's button ("ACTION" of a +/- pair's arrow too), "tree:LABEL" for a group,
// "file:ACTION" for a file chooser's button, "reset-parameters" for Reset parameters, "set:KEY" for a
// boolean parameter's checkbox; the centre in panel coordinates. Only items on screen are logged;
// null logs nothing.
struct PanelItem {
  std::string id;
  float x = 0, y = 0;
};
void set_panel_item_log(std::vector<PanelItem>* items);

// The file chooser of one file action (Action::file_chooser), as a modal popup: a folder listing
// (folders, then the files with the action's extensions), a path field that completes with Tab,
// and Open/Save. Saving starts in the user's folder (core/user_folders.h); the chosen path is
// given to controls.invoke("NAME:PATH"), so a shipped file is refused as everywhere else.
// With a chooser action (Controls::chooser) the button is that action's: a click invokes it (logged
// under its name too), and the chooser opens from the request as the action's key opens it.
void file_chooser_button(Controls& controls, const Action& action);  // labs/file_chooser.cpp
std::string file_button_label(const Action& action);                 // its words: "Open scene..."
// The open chooser's popup, and the one a chooser action asked for; draw_controls_panel calls it
// each frame whatever sections are open.
void draw_file_chooser(Controls& controls, const DataPaths& paths);
// Records where the widget just drawn lies, for the replayable click log (set_panel_item_log).
void log_panel_item(const std::string& id);
// "key X", or "no key" for an action without one (tooltips).
std::string key_text(const Action& action);

}  // namespace cglab
