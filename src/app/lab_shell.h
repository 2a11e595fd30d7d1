// What the desktop window (app/window_shell.cpp) and the page (web/web_shell.cpp) share around
// the lab host (app/lab_host.h): the launcher, the labs opened in this run (each kept as it was
// left when the student goes back to the launcher), the global keys (F1/? help, F2 panel, Esc back
// to the launcher; on the desktop also Ctrl+S, F12 and Ctrl+Q), one queue of the user's keys and
// mouse events handled in the order they came, the status overlay and the help overlay. One frame
// of it is drawn between ImGui::NewFrame and ImGui::Render by the shell's loop driver (the
// window's blocking loop, the browser's main loop), which owns the surface and the ImGui backends.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>

#include "app/docked_panel.h"
#include "app/lab_host.h"
#include "app/student_choice.h"
#include "labs/markdown_document.h"

namespace cglab {

// What the shell needs of the place it runs in.
struct ShellPlatform {
  // The desktop has Ctrl+Q, Ctrl+S, F12 and a quit; a page is closed by its tab and the browser
  // takes screenshots.
  bool desktop = true;
  std::function<double()> time;                             // seconds, for the messages' fade
  std::function<void()> quit;                               // desktop only
  std::function<void(const std::string& lab)> lab_shown;    // a lab opened; "" for the launcher
  std::function<void(LabHost& host)> first_opened;          // a lab's host just made (record, observe)
  std::function<std::string_view(std::string_view)> about;  // a lab's "About" text; may be null
  std::function<void(const LabHost& host, const DockLayout& layout)> save_view;  // Ctrl+S (desktop)
};

class LabShell {
 public:
  LabShell(ShellPlatform platform, bool panel_shown, int panel_width);

  // Opens lab `name` (made the first time, from `context`, null: the app's; found as it was left
  // after).
  LabHost& open_lab(const std::string& name, const LabContext* context = nullptr);
  void close_lab();
  LabHost* host() { return host_; }

  // From the surface's callbacks, as they arrive; handled in the next frame().
  void queue(UserInput input);
  // Frame `frame` begins (before the ImGui backends' NewFrame): the replay's events due by it.
  void begin(long long frame);
  // Just before ImGui::NewFrame: the replayed panel pointer, and Tab left to the labs.
  void prepare_imgui();
  // One frame, between ImGui::NewFrame and ImGui::Render, into a framebuffer of width × height.
  void frame(double dt, int width, int height);
  // The work time of the frame just finished (the readout's plot); `waited`: it waited for input.
  void frame_done(float work_ms, bool waited);

  // Whether the next frame must not wait for input (an animating lab, a replay, recent input, a
  // fading message).
  bool busy() const;
  bool take_screenshot_request() { return std::exchange(screenshot_requested_, false); }
  const std::string& lab_name() const { return lab_name_; }
  const std::string& message() const { return message_; }
  void say(const std::string& message) { message_ = message; }
  // The F1 help, on its "About this assignment" tab when `about` (and the lab has one).
  void show_help(bool about) { show_help_ = true, about_chosen_ = about; }
  bool panel_shown() const { return show_panel_; }
  int panel_width() const { return panel_width_; }  // its share at the last frame's window width

 private:
  void key(const std::string& key);
  void launcher_key(const std::string& key);
  void mouse(const MouseEvent& event);
  void menu_chosen(const PanelMenu& menu);
  void launcher();
  void stats_overlay();
  void overlay_message();
  void help_overlay();

  // The launcher's lab: opened with the student library chosen there, if any (student_choice.h).
  void open_from_launcher(const std::string& name);
  void student_library_chooser();  // the launcher's button, the choice and its file chooser

  ShellPlatform platform_;
  OpenedLabs opened_;
  StudentChoice student_choice_;
  LabHost* host_ = nullptr;  // the one shown, of opened_; null in the launcher
  std::string lab_name_;
  std::vector<UserInput> queued_;
  PanelPointer pointer_;
  bool show_help_ = false, show_panel_ = true;
  bool save_view_requested_ = false, screenshot_requested_ = false;
  std::size_t launcher_choice_ = 0;
  int panel_width_ = kDefaultPanelWidth;
  double panel_share_ = 0;    // of the window's width (0: from panel_width_ at the first frame)
  float overlay_bottom_ = 0;  // where the overlay ended last drawn (points): teaching windows go below
  int view_width_ = 1 << 30, framebuffer_height_ = 0;  // of this frame, in framebuffer pixels
  int idle_frames_ = 0;
  std::string message_, shown_message_;
  double message_since_ = 0;
  bool waiting_ = false;  // the last frame waited for an event (the lab is idle)
  std::array<float, 120> frame_times_{};
  bool about_chosen_ = false;  // the About tab is to be selected at the help's next frame
  std::string about_lab_;      // the lab whose about page about_blocks_ holds
  std::vector<MarkdownBlock> about_blocks_;
  std::size_t frame_count_ = 0;
};

}  // namespace cglab
