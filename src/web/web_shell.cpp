// See web_shell.h. One frame per browser animation frame: events (GLFW's callbacks) → lab update
// with the measured dt → draw in the view left of the docked panel → panel, launcher, help → swap.
#include "web/web_shell.h"

#include <emscripten.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <memory>
#include <optional>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_frames.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "app/launcher_input.h"
#include "app/mouse_routing.h"
#include "gl/gl.h"
#include "gl/window.h"
#include "labs/panel.h"

namespace cglab::web {

namespace {

// The body is JavaScript: clang-format would split its === and !==.
// clang-format off
EM_JS(void, report_to_page, (const char* kind, const char* text), {
  if (typeof Module.cglabReport === 'function') Module.cglabReport(UTF8ToString(kind), UTF8ToString(text));
});
// clang-format on

class WebShell {
 public:
  explicit WebShell(const PageOptions& options) : window_(options.width, options.height, "cglab") {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_.native_handle(), true);
    ImGui_ImplOpenGL3_Init("#version 300 es");
    window_.on_key = [this](const std::string& key) { key_pressed(key); };
    window_.on_mouse = [this](const MouseEvent& e) { pending_mouse_.push_back(e); };
    if (!options.lab.empty()) {
      open_lab(options.lab);
      for (const auto& s : options.set) lab_->controls().set(s);
      for (const auto& list : options.input) lab_->controls().invoke_all(list);
    }
    last_ = window_.time();
  }

  void frame() {
    window_.process_events(false);
    const double now = window_.time();
    const double dt = now - last_;
    last_ = now;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput && io.KeyMap[ImGuiKey_Tab] >= 0)
      io.KeysDown[io.KeyMap[ImGuiKey_Tab]] = false;  // Tab is the labs'
    ImGui::NewFrame();
    const auto [width, height] = window_.framebuffer_size();
    glViewport(0, 0, width, height);
    const DockLayout layout = dock_layout(width, height, show_panel_, panel_width_);
    view_width_ = lab_ ? layout.view_width : width;
    // This frame's mouse events, routed now that ImGui has seen the pointer (app/mouse_routing.h).
    for (const MouseEvent& e : pending_mouse_)
      if (lab_ && mouse_reaches_view(e, ImGui::GetIO().WantCaptureMouse, view_width_)) lab_->mouse(e);
    pending_mouse_.clear();
    if (lab_) {
      try {
        frames_->step(dt, layout);
      } catch (const std::exception& e) {
        message_ = e.what();
      }
      if (show_panel_)
        panel_width_ = frames_->panel(find_lab(lab_name_)->title, width, height, layout.panel_width, &message_);
    } else {
      glClearColor(0.11f, 0.12f, 0.14f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      launcher();
    }
    status_line(io);
    if (show_help_) help();
    ImGui::Render();
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    window_.swap_buffers();
    if (message_ != reported_) report_to_page("message", message_.c_str()), reported_ = message_;
  }

 private:
  // A lab reopened from the launcher is as it was left (app/lab_frames.h, OpenedLabs).
  void open_lab(const std::string& name) {
    close_lab();
    OpenedLabs::Opened& opened = opened_.open(name, {}, {}, [](OpenedLabs::Opened& o) {
      // Every change through Controls — panel, key or URL — reaches the page too (tests/web read it).
      o.lab->controls().set_observer([](const std::string& event) { report_to_page("event", event.c_str()); });
    });
    lab_ = opened.lab.get();
    frames_ = opened.frames.get();
    lab_name_ = name;
    report_to_page("lab", name.c_str());
  }
  void close_lab() {
    if (!lab_) return;
    lab_ = nullptr;
    frames_ = nullptr;
    lab_name_.clear();
    report_to_page("lab", "");
  }

  // The desktop's keys (README "Keys"), less Ctrl+Q and F12: a page is closed by its tab, and the
  // browser takes screenshots.
  void key_pressed(const std::string& key) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard || io.WantTextInput) return;
    if (key == "F1" || key == "?") {
      show_help_ = !show_help_;
      return;
    }
    if (key == "F2") {
      show_panel_ = !show_panel_;
      return;
    }
    if (key == "Escape") {
      if (show_help_)
        show_help_ = false;
      else
        close_lab();
      return;
    }
    try {
      if (!lab_)
        launcher_key(key);
      else if (const Action* a = lab_->controls().find_action_by_key(key))
        lab_->controls().invoke(a->name);
    } catch (const std::exception& e) {
      message_ = e.what();
    }
  }

  // The desktop launcher's keys (app/launcher_input.h), less Esc's quit: a page is closed by its tab.
  void launcher_key(const std::string& key) {
    const LauncherAction action = launcher_action(key, labs().size(), choice_);
    if (action.kind == LauncherAction::Kind::Open)
      open_lab(labs()[action.lab].name);
    else if (action.kind == LauncherAction::Kind::Select)
      choice_ = action.lab;
  }

  void launcher() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.45f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0));
    ImGui::Begin("cglab - a computer-graphics lab", nullptr,
                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped("Choose a lab (click, %s, or Up/Down and Enter). F1 shows its keys, Esc comes back here.",
                       launcher_number_keys(labs().size()).c_str());
    ImGui::Separator();
    std::size_t index = 0;
    for (const LabInfo& info : labs()) {
      ImGui::PushID(info.name);
      const bool chosen = index == choice_;
      if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      const std::string label = std::to_string(++index) + "  " + info.title;
      if (ImGui::Button(label.c_str(), ImVec2(180, 0))) open_lab(info.name);
      if (chosen) ImGui::PopStyleColor();
      ImGui::SameLine();
      ImGui::TextWrapped("%s", info.description);
      ImGui::PopID();
    }
    ImGui::End();
  }

  void status_line(const ImGuiIO& io) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##stats", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
    ImGui::Text("%.0f fps   F1 help  F2 panel%s", io.Framerate, lab_ ? "  Esc launcher" : "");
    if (lab_) {
      const std::string status = lab_->status();
      if (!status.empty()) ImGui::TextUnformatted(status.c_str());
    }
    if (!message_.empty()) ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, 1), "%s", message_.c_str());
    ImGui::End();
  }

  void help() {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.92f, display.y * 0.9f));
    ImGui::Begin("Help (F1 or ? to close)", &show_help_,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted("Global keys:  F1 / ?  this help    F2  panel on/off    Esc  back to the launcher");
    ImGui::Separator();
    if (lab_)
      draw_key_help(lab_->controls());
    else
      ImGui::TextUnformatted("Click a lab in the launcher to open it.");
    ImGui::End();
  }

  gl::Window window_;
  OpenedLabs opened_;            // torn down before the window's context goes
  Lab* lab_ = nullptr;           // the one shown, of opened_; null in the launcher
  LabFrames* frames_ = nullptr;  // its frame loop
  std::string lab_name_, message_, reported_;
  bool show_help_ = false, show_panel_ = true;
  std::size_t choice_ = 0;  // the launcher's selected lab
  int panel_width_ = kDefaultPanelWidth, view_width_ = 1 << 30;
  std::vector<MouseEvent> pending_mouse_;
  double last_ = 0;
};

}  // namespace

void start_web_shell(const PageOptions& options) {
  static std::optional<WebShell> shell;  // lives as long as the page
  shell.emplace(options);
  emscripten_set_main_loop_arg([](void* s) { static_cast<WebShell*>(s)->frame(); }, &*shell, 0, false);
}

}  // namespace cglab::web
