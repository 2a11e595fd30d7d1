// The ImGui panel generated from a lab's Controls: one widget per parameter
// with a readable label (booleans as checkboxes, choices as combos, wide integer ranges on a log
// slider, inactive rows hidden), one button per action — a +/- pair as one row of arrow buttons —
// each with a tooltip giving its help and its key, the file actions as Open…/Save As… buttons of
// a small built-in file chooser, and a reset button. Labs add their own widgets in LabView::panel().
#pragma once

#include <functional>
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

// A widget's label beside it while both fit the panel's width, else on a line of its own above
// it, the widget then as wide as the panel: returns the label to give the widget ("##LABEL" when
// the label went above).
std::string fitted_label(const std::string& label);
// A collapsing header's or tree node's label that fits the panel's width: `title`, or as much of
// it as fits and "…" (the header keeps `title`'s ID, so it stays open or closed as the panel is
// resized).
std::string fitted_title(const std::string& title);
// The same for a button's label.
std::string fitted_button_label(const std::string& label);
// A bullet and its text, wrapped at the panel's edge (ImGui::BulletText does not wrap).
void wrapped_bullet(const std::string& text);

// The teaching windows (flight's k and f windows, the particles' "why" window) dock in the view's
// part below the window's status overlay, so they never cover it, the panel or each other. The
// area is in ImGui points; the shell sets it before the lab's panel each frame, and a frame whose
// shell set none (`cglab shot --panel`, no overlay) uses the view left of the panel.
struct TeachingArea {
  float x = 0, y = 0, width = 0, height = 0;
};
void set_teaching_area(const TeachingArea& area);
// Called by the docked panel before the lab's widgets: this frame's area (the shell's, else
// `fallback`) and an empty row of windows; the next frame starts over.
void begin_teaching_windows(const TeachingArea& fallback);
// The rectangle of every teaching window of this frame, in the order they were begun (the layout
// test checks them against the overlay and the panel).
std::vector<TeachingArea> teaching_windows();
// ImGui::Begin of a teaching window in its place of the area: side by side while each still gets
// kTeachingMinWidth points (each at most `preferred` wide), else one above the other; as high as
// `preferred` allows (`fit_content`: as large as its content, up to that). What does not fit
// scrolls. Always pair with ImGui::End().
inline constexpr float kTeachingMinWidth = 240;
bool begin_teaching_window(const char* title, float preferred_width, float preferred_height, bool fit_content);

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
// Where the built-in chooser is not what the user needs (the page: its files are in the browser's
// own memory, the user's are on their disk), a handler given the file action instead: true when it
// took the action (the browser's file picker for an Open, a download for a Save As), false to
// open the built-in chooser after all. An empty handler: the built-in chooser always.
using FileChooserHandler = std::function<bool(Controls& controls, const Action& action)>;
void set_file_chooser_handler(FileChooserHandler handler);
// The open chooser's popup, and the one a chooser action asked for; draw_controls_panel calls it
// each frame whatever sections are open.
void draw_file_chooser(Controls& controls, const DataPaths& paths);
// What the chooser's last save or open did ("saved config to /…/x.config"), once; empty when
// nothing was done since the last call. The window shows it as its message.
std::string take_file_chooser_report();
// The failure the chooser shows now, wrapped inside it (empty: none).
std::string file_chooser_error();
// Esc: closes every open popup (a file dialog, a menu of the menu bar, a context menu) and says
// whether there was one; called within a frame.
bool close_open_popups();
// Records where the widget just drawn lies, for the replayable click log (set_panel_item_log).
void log_panel_item(const std::string& id);
// "key X", or "no key" for an action without one (tooltips).
std::string key_text(const Action& action);

}  // namespace cglab
