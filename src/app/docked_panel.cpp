// See docked_panel.h.
#include "app/docked_panel.h"

#include <imgui.h>
#include <imgui_internal.h>
#ifndef __EMSCRIPTEN__
#include <imgui_impl_opengl2.h>
#endif

#include <algorithm>
#include <utility>

#include "gl/gl.h"
#include "labs/panel.h"
#include "labs/ui_fonts.h"

namespace cglab {

DockLayout dock_layout(int width, int height, bool panel_shown, int preferred_width) {
  DockLayout layout{width, height, 0};
  if (!panel_shown) return layout;
  const int widest = std::max(1, width * 45 / 100);
  layout.panel_width = std::clamp(preferred_width, std::min(kPanelMinWidth, widest), widest);
  layout.view_width = std::max(1, width - layout.panel_width);
  return layout;
}

float overlay_width(float view_width) { return std::max(40.0f, view_width - 2 * kOverlayMargin); }

namespace {

void menu_bar(PanelMenu& menu) {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    menu.save_image = ImGui::MenuItem("Save image (the view)", "Ctrl+S");
    menu.record_video = ImGui::MenuItem("Record video (the view), start/stop", "Ctrl+R");
    menu.screenshot = ImGui::MenuItem("Screenshot (the window)", "F12");
    ImGui::Separator();
    menu.launcher = ImGui::MenuItem("Back to the launcher", "Esc");
    menu.quit = ImGui::MenuItem("Quit", "Ctrl+Q");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    menu.toggle_panel = ImGui::MenuItem("Hide the panel", "F2");
    menu.help = ImGui::MenuItem("Help: keys and mouse", "F1");
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

}  // namespace

int draw_docked_panel(LabModel& model, LabView& view, const std::string& title, int width, int height, int panel_width,
                      std::string* message, PanelMenu* menu) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width), 0), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(panel_width), static_cast<float>(height)), ImGuiCond_Always);
  // The user may resize it between 160 pixels and the layout's 45 %; below ~355 pixels of window
  // 45 % is less than 160, and the rule wins (the panel never reaches over the view).
  const float widest = static_cast<float>(dock_layout(width, height, true, width).panel_width);
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(std::min(static_cast<float>(kPanelMinWidth), widest), static_cast<float>(height)),
      ImVec2(widest, static_cast<float>(height)));
  ImGui::Begin(title.c_str(), nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_MenuBar);
  PanelMenu choices;
  menu_bar(choices);
  if (menu) *menu = choices;
  ImGuiWindow* const panel_window = ImGui::GetCurrentWindow();
  try {
    // The file chooser's shipped files: the lab's own data paths.
    // Every text line of the panel (the generated one and the lab's own) wraps at the panel's
    // right edge instead of running past it (ImGui's Text follows the wrap position).
    ImGui::PushTextWrapPos(0.0f);
    // The lab's teaching windows: where the shell's overlay leaves room, else the view's corner.
    begin_teaching_windows(TeachingArea{kOverlayMargin, kOverlayMargin,
                                        static_cast<float>(width - panel_width) - 2 * kOverlayMargin,
                                        static_cast<float>(height) - 2 * kOverlayMargin});
    draw_controls_panel(model.controls(), model.context().paths);
    view.panel();
    ImGui::PopTextWrapPos();
  } catch (const std::exception& e) {
    // A change thrown out of the middle of a widget (a button whose action fails, a combo's choice
    // that does not load) leaves ImGui's ID, tree and popup stacks as they were at the throw:
    // close what it opened, so the frame ends balanced instead of failing ImGui's assertion.
    while (ImGui::GetCurrentWindow() != panel_window) {
      ImGui::ErrorCheckEndWindowRecover(nullptr);
      if (ImGui::GetCurrentWindow()->Flags & ImGuiWindowFlags_ChildWindow)
        ImGui::EndChild();
      else
        ImGui::End();
    }
    ImGui::ErrorCheckEndWindowRecover(nullptr);
    if (message) *message = e.what();
  }
  // A save or open through the file chooser says what it did, with the path it used.
  if (std::string done = take_file_chooser_report(); !done.empty() && message) *message = std::move(done);
  const int resized = static_cast<int>(ImGui::GetWindowWidth());
  ImGui::End();
  return resized;
}

void PanelPointer::feed() {
  bool changed_button = false;
  while (!queue_.empty()) {
    const PanelMouse& m = queue_.front();
    const bool presses = m.type != PanelMouse::Type::Move;
    if (presses && changed_button) break;  // the next frame's
    changed_button = changed_button || presses;
    x_ = m.x, y_ = m.y, active_ = true;
    if (presses) down_ = m.type == PanelMouse::Type::Press;
    queue_.pop_front();
  }
  if (!active_) return;
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(x_, y_);
  io.MouseDown[0] = down_;
}

#ifndef __EMSCRIPTEN__
HeadlessImGui::HeadlessImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  install_ui_fonts(1.0f);  // a shot's pixels are the window's at content scale 1
  ImGui_ImplOpenGL2_Init();
}

HeadlessImGui::~HeadlessImGui() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext();
}

void HeadlessImGui::begin(int width, int height, PanelPointer* pointer) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;  // the shot's fixed step
  ImGui_ImplOpenGL2_NewFrame();
  if (pointer) pointer->feed();
  ImGui::NewFrame();
}

void HeadlessImGui::end(bool draw) {
  ImGui::Render();
  if (!draw) return;
  glViewport(0, 0, static_cast<int>(ImGui::GetIO().DisplaySize.x), static_cast<int>(ImGui::GetIO().DisplaySize.y));
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}
#endif

}  // namespace cglab
