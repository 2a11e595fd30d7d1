// See docked_panel.h.
#include "app/docked_panel.h"

#include <imgui.h>
#ifndef __EMSCRIPTEN__
#include <imgui_impl_opengl2.h>
#endif

#include <algorithm>

#include "gl/gl.h"
#include "labs/panel.h"

namespace cglab {

DockLayout dock_layout(int width, int height, bool panel_shown, int preferred_width) {
  DockLayout layout{width, height, 0};
  if (!panel_shown) return layout;
  layout.panel_width = std::clamp(preferred_width, 1, std::max(1, width * 45 / 100));
  layout.view_width = std::max(1, width - layout.panel_width);
  return layout;
}

int draw_docked_panel(Lab& lab, const std::string& title, int width, int height, int panel_width, std::string* message) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width), 0), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(panel_width), static_cast<float>(height)), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(160, static_cast<float>(height)), ImVec2(static_cast<float>(width) * 0.8f, static_cast<float>(height)));
  ImGui::Begin(title.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  try {
    draw_controls_panel(lab.controls());
    lab.panel();
  } catch (const std::exception& e) {
    if (message) *message = e.what();
  }
  const int resized = static_cast<int>(ImGui::GetWindowWidth());
  ImGui::End();
  return resized;
}

#ifndef __EMSCRIPTEN__
HeadlessImGui::HeadlessImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplOpenGL2_Init();
}

HeadlessImGui::~HeadlessImGui() {
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext();
}

void HeadlessImGui::begin(int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60.0f;  // the shot's fixed step
  ImGui_ImplOpenGL2_NewFrame();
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
