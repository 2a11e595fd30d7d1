// See lab_shell.h.
#include "app/lab_shell.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "app/launcher_input.h"
#include "core/user_folders.h"
#include "gl/gl.h"
#include "labs/markdown_view.h"
#include "labs/panel.h"
#include "labs/ui_fonts.h"

namespace cglab {

LabShell::LabShell(ShellPlatform platform, bool panel_shown, int panel_width)
    : platform_(std::move(platform)), show_panel_(panel_shown), panel_width_(panel_width) {}

LabHost& LabShell::open_lab(const std::string& name, const LabContext* context) {
  // The window's --student library is the launcher's choice too, for the labs opened from there.
  if (context && !context->student_library.empty() && student_choice_.library().empty()) try {
      student_choice_.controls().invoke("student-library:" + context->student_library);
    } catch (const Error&) {
      // gone since --student checked it: the launcher offers none
    }
  LabHost& host = opened_.open(name, platform_.first_opened, context);
  host_ = &host;
  lab_name_ = name;
  idle_frames_ = 0;
  if (platform_.lab_shown) platform_.lab_shown(name);
  return host;
}

// Back to the launcher; the lab stays as it is, for when it is opened again.
void LabShell::close_lab() {
  if (!host_) return;
  host_ = nullptr;
  lab_name_.clear();
  if (platform_.lab_shown) platform_.lab_shown("");
}

void LabShell::queue(UserInput input) {
  idle_frames_ = 0;
  queued_.push_back(std::move(input));
}

void LabShell::begin(long long frame) {
  if (host_) host_->begin(frame, &pointer_);
}

void LabShell::prepare_imgui() {
  pointer_.feed();  // replayed panel clicks (none: the real mouse)
  // Tab belongs to the labs (flight: the other helicopter) unless a text field is being edited:
  // ImGui would otherwise also move keyboard focus into the panel, where later keys edit sliders.
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput && io.KeyMap[ImGuiKey_Tab] >= 0) io.KeysDown[io.KeyMap[ImGuiKey_Tab]] = false;
}

bool LabShell::busy() const { return (host_ && (host_->animating() || host_->replay_pending())) || idle_frames_ <= 2; }

void LabShell::frame(double dt, int width, int height) {
  glViewport(0, 0, width, height);
  // The panel keeps its share of the window's width as the window is resized (within the
  // layout's minimum and maximum, docked_panel.h); the share is what it had when first shown or
  // what the user dragged it to.
  if (panel_share_ <= 0) panel_share_ = static_cast<double>(panel_width_) / std::max(width, 1);
  panel_width_ = static_cast<int>(std::lround(panel_share_ * width));
  // The view gets the window left of the docked panel: nothing of it lies under the panel.
  const DockLayout layout = dock_layout(width, height, show_panel_, panel_width_);
  view_width_ = host_ ? layout.view_width : width;
  framebuffer_height_ = height;
  // This frame's keys and mouse events, in the order they came, now that ImGui has seen the
  // pointer and the keyboard (app/mouse_routing.h). A key may close or open a lab.
  std::vector<UserInput> inputs = std::exchange(queued_, {});
  for (const UserInput& input : inputs) {
    if (input.is_key)
      key(input.key);
    else
      mouse(input.mouse);
  }
  if (host_) {
    try {  // a lab that fails mid-frame says why in the panel; the session goes on
      host_->step(dt, layout);
    } catch (const std::exception& e) {
      message_ = e.what();
    }
    if (std::exchange(save_view_requested_, false) && platform_.save_view) platform_.save_view(*host_, layout);
    if (platform_.view_drawn) platform_.view_drawn(*host_, layout);
    stats_overlay();  // before the panel: the lab's teaching windows dock below it
    if (show_panel_) {
      set_panel_scope(lab_name_);
      const float scale = std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1e-3f);
      const float top = overlay_bottom_ + kOverlayMargin;
      set_teaching_area(TeachingArea{kOverlayMargin, top, overlay_width(view_width_ / scale),
                                     ImGui::GetIO().DisplaySize.y - top - kOverlayMargin});
      PanelMenu menu;
      const int shown_width = host_->panel(width, height, layout.panel_width, &message_, &menu);
      if (shown_width != layout.panel_width) panel_share_ = static_cast<double>(shown_width) / std::max(width, 1);
      menu_chosen(menu);
    }
  } else {
    glClearColor(0.11f, 0.12f, 0.14f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    stats_overlay();  // first: the launcher goes below it
    launcher();
  }
  if (show_help_) help_overlay();
  ++idle_frames_;
}

void LabShell::frame_done(float work_ms, bool waited) {
  // The readout's frame time is the work of a frame (update, draw, panel, swap), not the time
  // spent waiting for the next event while the lab is idle.
  frame_times_[frame_count_ % frame_times_.size()] = work_ms;
  ++frame_count_;
  waiting_ = waited;
  // fps and ms/frame over the same frames (app/frame_readout.h); a frame that waited for input
  // is no frame rate, and the count starts again after it.
  const double now = platform_.time ? platform_.time() : 0.0;
  if (waited)
    readout_.clear();
  else if (last_frame_end_ >= 0)
    readout_.add(now - last_frame_end_, work_ms);
  last_frame_end_ = now;
}

void LabShell::mouse(const MouseEvent& e) {
  if (!host_) return;
  const ImGuiIO& io = ImGui::GetIO();
  try {
    host_->mouse(e, io.WantCaptureMouse, view_width_, framebuffer_height_,
                 1.0f / std::max(io.DisplayFramebufferScale.x, 1e-3f),
                 1.0f / std::max(io.DisplayFramebufferScale.y, 1e-3f));
  } catch (const std::exception& error) {
    message_ = error.what();
  }
}

void LabShell::key(const std::string& key) {
  if (platform_.desktop && key == "Ctrl+Q") {  // quits from anywhere, even while a panel widget has the keyboard
    platform_.quit();
    return;
  }
  // Esc closes an open dialog or menu first (even while its path field has the keyboard); the
  // lab is left only by an Esc that found none.
  if (key == "Escape" && close_open_popups()) return;
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  if (key == "F1" || key == "?") {
    show_help_ = !show_help_;
    return;
  }
  if (key == "F12") {  // the page downloads it (web/web_shell.cpp)
    screenshot_requested_ = true;
    return;
  }
  if (key == "Ctrl+S") {
    save_view_requested_ = host_ != nullptr;
    return;
  }
  if (platform_.desktop && key == "Ctrl+R") {
    video_requested_ = host_ != nullptr;
    return;
  }
  if (key == "F2") {
    show_panel_ = !show_panel_;
    return;
  }
  if (key == "Escape" && (show_help_ || host_ || !platform_.desktop)) {
    if (show_help_)
      show_help_ = false;
    else
      close_lab();
    return;
  }
  try {
    if (!host_)
      launcher_key(key);  // Esc in the desktop's launcher quits
    else
      host_->key(key);
  } catch (const std::exception& e) {
    message_ = e.what();
  }
}

// The launcher from the keyboard (app/launcher_input.h): a number opens a lab, Up/Down choose one,
// Enter opens it, Esc quits (the desktop; a page is closed by its tab).
void LabShell::launcher_key(const std::string& key) {
  const LauncherAction action = launcher_action(key, labs().size(), launcher_choice_);
  switch (action.kind) {
    case LauncherAction::Kind::Open:
      open_from_launcher(labs()[action.lab].name);
      break;
    case LauncherAction::Kind::Select:
      launcher_choice_ = action.lab;
      break;
    case LauncherAction::Kind::Quit:
      if (platform_.desktop) platform_.quit();
      break;
    case LauncherAction::Kind::Nothing:
      break;
  }
}

// The panel's menu: the same requests as the keys (a saved image is read next frame, before the
// panel is drawn over the view).
void LabShell::menu_chosen(const PanelMenu& menu) {
  if (menu.save_image) save_view_requested_ = true;
  if (menu.screenshot) screenshot_requested_ = true;
  if (menu.record_video) video_requested_ = true;
  if (menu.toggle_panel) show_panel_ = false;
  if (menu.help) show_help_ = true;
  if (menu.quit && platform_.desktop) platform_.quit();
  if (menu.launcher) close_lab();
}

// The launcher's list, centred in the window below the overlay and never wider or taller than
// that room (a small window scrolls it); its buttons as wide as the longest lab name.
void LabShell::launcher() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float top = overlay_bottom_ + kOverlayMargin;
  const float room_height = std::max(1.0f, display.y - top - kOverlayMargin);
  const float width = std::min(620.0f * ImGui::GetFontSize() / kUiFontSize, display.x - 2 * kOverlayMargin);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, top + room_height * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(width, 0));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, room_height));
  ImGui::Begin("cglab - a computer-graphics lab", nullptr,
               ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
  float button_width = ImGui::CalcTextSize("Quit  (Ctrl+Q)").x;
  for (std::size_t i = 0; i < labs().size(); ++i)
    button_width =
        std::max(button_width, ImGui::CalcTextSize((std::to_string(i + 1) + "  " + labs()[i].title).c_str()).x);
  button_width += 2 * ImGui::GetStyle().FramePadding.x;
  ImGui::TextWrapped(
      "Choose a lab (click, %s, or Up/Down and Enter). Each follows one programming assignment of the course; "
      "F1 shows its keys, Esc comes back here%s.",
      launcher_number_keys(labs().size()).c_str(), platform_.desktop ? "; Esc here or Ctrl+Q quits" : "");
  ImGui::Separator();
  std::size_t index = 0;
  std::string chosen_lab;
  for (const LabInfo& info : labs()) {
    ImGui::PushID(info.name);
    const bool chosen = index == launcher_choice_;
    if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    const std::string label = std::to_string(++index) + "  " + info.title;
    if (ImGui::Button(label.c_str(), ImVec2(button_width, 0))) chosen_lab = info.name;
    if (chosen) ImGui::PopStyleColor();
    ImGui::SameLine();
    ImGui::TextWrapped("%s", info.description);
    ImGui::PopID();
  }
  if (platform_.desktop) {  // a page cannot start the child process a student's library runs in
    ImGui::Separator();
    student_library_chooser();
    ImGui::Separator();
    if (ImGui::Button("Quit  (Ctrl+Q)", ImVec2(button_width, 0))) platform_.quit();
  }
  ImGui::End();
  if (!chosen_lab.empty()) open_from_launcher(chosen_lab);
}

void LabShell::student_library_chooser() {
  // A student's library for the labs opened from here, as --student LIB.so (docs/exercises.md).
  Controls& student = student_choice_.controls();
  if (const Action* choose = student.find_action("student-library")) file_chooser_button(student, *choose);
  ImGui::SameLine();
  if (!student_choice_.library().empty() && ImGui::Button("No student library")) student.invoke("no-student-library");
  ImGui::TextWrapped("%s", student_choice_.message().empty() ? "No student library: the labs run cglab's own code."
                                                             : student_choice_.message().c_str());
  draw_file_chooser(student, app_lab_context().paths);
  // The chooser's own sentence for the open is the message above ("Student library PATH: …"); taken
  // here, it is not shown later as a lab's message.
  take_file_chooser_report();
}

void LabShell::open_from_launcher(const std::string& name) {
  if (student_choice_.library().empty()) {
    open_lab(name);
    return;
  }
  std::string refusal;
  const LabContext context = student_choice_.context_for(name, app_lab_context(), &refusal);
  open_lab(name, &context);
  if (!refusal.empty()) say(refusal);
}

void LabShell::stats_overlay() {
  // Over the view only, never reaching under the panel: as wide as the view allows (docked_panel.h).
  const float wide = overlay_width(view_width_ / std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1e-3f));
  ImGui::SetNextWindowPos(ImVec2(kOverlayMargin, kOverlayMargin), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(wide, ImGui::GetIO().DisplaySize.y));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("##stats", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
  const std::size_t n = std::min(frame_count_, frame_times_.size());
  float latest = n ? frame_times_[(frame_count_ - 1) % frame_times_.size()] : 0.0f, worst = 1.0f;
  for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, frame_times_[i]);
  ImGui::PushTextWrapPos(wide - 2 * ImGui::GetStyle().WindowPadding.x);
  // A small view keeps most of itself for the lab: the readout shrinks to one line (the whole of
  // it in the line's tooltip), the messages still below it while they last.
  const float em = ImGui::GetFontSize() / kUiFontSize;
  const ImGuiIO& io = ImGui::GetIO();
  const bool compact = wide < 620 * em || io.DisplaySize.y < 480 * em;
  if (compact) {
    if (waiting_)
      ImGui::TextWrapped("idle  %.1f ms  F1 help", latest);
    else
      ImGui::TextWrapped("%.0f fps = %.1f ms  F1 help", readout_.fps(), readout_.frame_ms());  // the same frames
    if (ImGui::IsItemHovered() && host_) ImGui::SetTooltip("%s", host_->status().c_str());
    overlay_message();
    overlay_bottom_ = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
    ImGui::PopTextWrapPos();
    ImGui::End();
    return;
  }
  const char* keys = platform_.desktop
                         ? (host_ ? "F1 help  F12 screenshot  Esc launcher" : "F1 help  F12 screenshot  Esc quit")
                         : (host_ ? "F1 help  F12 screenshot  Esc launcher" : "F1 help  F12 screenshot");
  if (waiting_)
    ImGui::TextWrapped("idle (waiting for input)  last frame %.2f ms   %s", latest, keys);
  else
    ImGui::TextWrapped("%.0f fps = %.1f ms/frame, %.1f ms of it work   %s", readout_.fps(), readout_.frame_ms(),
                       readout_.work_ms(), keys);
  // Scaled to the slowest frame shown, so both a 2 ms and a 200 ms lab read clearly.
  char scale[48];
  std::snprintf(scale, sizeof scale, "frame work, 0-%.0f ms", std::ceil(worst * 1.25f));
  ImGui::PlotLines("##frametimes", frame_times_.data(), static_cast<int>(n),
                   n < frame_times_.size() ? 0 : static_cast<int>(frame_count_ % frame_times_.size()), scale, 0.0f,
                   std::ceil(worst * 1.25f),
                   ImVec2(std::min(300.0f, wide - 2 * ImGui::GetStyle().WindowPadding.x), 40));
  if (host_) {
    const std::string status = host_->status();
    if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
  }
  overlay_message();
  overlay_bottom_ = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
  ImGui::PopTextWrapPos();
  ImGui::End();
}

// Messages (saved screenshots, errors from actions) stay 4 s, then fade out over 1 s.
void LabShell::overlay_message() {
  const double now = platform_.time ? platform_.time() : 0.0;
  if (message_ != shown_message_) shown_message_ = message_, message_since_ = now;
  const double age = now - message_since_;
  if (!message_.empty() && age < 5.0) {
    const float alpha = static_cast<float>(std::clamp(5.0 - age, 0.0, 1.0));
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.4f, alpha));
    ImGui::TextWrapped("%s", message_.c_str());
    ImGui::PopStyleColor();
    idle_frames_ = 0;  // keep drawing until the message has faded
  }
}

void LabShell::help_overlay() {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  // Never taller or wider than the window: the help scrolls instead (flight's list is long).
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.92f, display.y * 0.9f));
  ImGui::Begin("Help (F1 or ? to close)", &show_help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (platform_.desktop)
    ImGui::TextWrapped(
        "Global keys:  F1 / ?  this help    F2  panel on/off    Ctrl+S  save the view as an image (to %s)    Ctrl+R  "
        "start/stop recording the view as a video (MP4, there too)    F12  screenshot of the window to "
        "screenshots/    Esc  back to the launcher (or close a dialog or menu)    Ctrl+Q  quit",
        pictures_folder().string().c_str());
  else
    ImGui::TextUnformatted(
        "Global keys:  F1 / ?  this help    F2  panel on/off    Ctrl+S  download the view as an image    F12  "
        "download a screenshot of the canvas    Esc  back to the launcher");
  ImGui::Separator();
  if (!host_) {
    ImGui::Text("Click a lab in the launcher (or press %s) to open it.", launcher_number_keys(labs().size()).c_str());
  } else if (ImGui::BeginTabBar("help")) {
    if (ImGui::BeginTabItem("Keys and mouse")) {
      ImGui::Text("%s - keys and actions", host_->info().title);
      draw_key_help(host_->controls());
      ImGui::EndTabItem();
    }
    const std::string_view about = platform_.about ? platform_.about(lab_name_) : std::string_view{};
    const ImGuiTabItemFlags chosen = std::exchange(about_chosen_, false) ? ImGuiTabItemFlags_SetSelected : 0;
    if (!about.empty() && ImGui::BeginTabItem("About this assignment", nullptr, chosen)) {
      // The page's Markdown as formatted text (labs/markdown_view.h), parsed once per lab shown.
      if (about_lab_ != lab_name_) about_lab_ = lab_name_, about_blocks_ = parse_markdown(about);
      draw_markdown(about_blocks_, std::min(display.x * 0.85f, 900.0f * ImGui::GetFontSize() / kUiFontSize));
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace cglab
