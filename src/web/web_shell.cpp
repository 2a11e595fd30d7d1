// See web_shell.h. One frame per browser animation frame: events (GLFW's callbacks, queued) → the
// shell's frame (app/lab_shell.h: the input, the lab's update with the measured dt, its draw left
// of the docked panel, panel, launcher, overlays) → swap.
#include "web/web_shell.h"

#include <emscripten.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <memory>
#include <optional>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_host.h"
#include "app/lab_shell.h"
#include "gl/gl.h"
#include "gl/window.h"
#include "labs/ui_fonts.h"

namespace cglab::web {

namespace {

// The body is JavaScript: clang-format would split its === and !==.
// clang-format off
EM_JS(void, report_to_page, (const char* kind, const char* text), {
  if (typeof Module.cglabReport === 'function') Module.cglabReport(UTF8ToString(kind), UTF8ToString(text));
});
// clang-format on

// The page's surface (the canvas, through Emscripten's GLFW) and its loop driver's frame (one per
// browser animation frame), around the shell the desktop shares (app/lab_shell.h).
class WebShell {
 public:
  explicit WebShell(const PageOptions& options)
      : window_(options.width, options.height, "cglab"), shell_(std::in_place, platform(), true, kDefaultPanelWidth) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    install_ui_fonts(window_.ui_scale());
    ImGui_ImplGlfw_InitForOpenGL(window_.native_handle(), true);
    ImGui_ImplOpenGL3_Init("#version 300 es");
    window_.on_key = [this](const std::string& key) { shell_->queue(UserInput{true, key, {}}); };
    window_.on_mouse = [this](const MouseEvent& e) { shell_->queue(UserInput{false, {}, e}); };
    if (!options.lab.empty()) {
      LabHost& host = shell_->open_lab(options.lab);
      for (const auto& s : options.set) host.controls().set(s);
      for (const auto& list : options.input) host.controls().invoke_all(list);
    }
    last_ = window_.time();
  }

  void frame() {
    window_.process_events(false);
    shell_->begin(frame_);
    const double now = window_.time();
    const double dt = now - last_;
    last_ = now;
    // The canvas resized for another devicePixelRatio: the fonts again at its size (labs/ui_fonts.h).
    if (update_ui_fonts(window_.ui_scale())) ImGui_ImplOpenGL3_DestroyDeviceObjects();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    shell_->prepare_imgui();
    ImGui::NewFrame();
    const auto [width, height] = window_.framebuffer_size();
    shell_->frame(dt, width, height);
    ImGui::Render();
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    window_.swap_buffers();
    shell_->frame_done(static_cast<float>((window_.time() - now) * 1000.0), false);
    ++frame_;
    if (shell_->message() != reported_) reported_ = shell_->message(), report_to_page("message", reported_.c_str());
  }

 private:
  ShellPlatform platform() {
    ShellPlatform p;
    p.desktop = false;
    p.time = [this] { return window_.time(); };
    p.lab_shown = [](const std::string& lab) { report_to_page("lab", lab.c_str()); };
    p.first_opened = [](LabHost& host) {
      // Every change through Controls — panel, key or URL — reaches the page too (tests/web read it).
      host.controls().set_observer([](const std::string& event) { report_to_page("event", event.c_str()); });
    };
    return p;
  }

  gl::Window window_;
  std::optional<LabShell> shell_;  // its labs torn down before the window's context goes
  std::string reported_;
  long long frame_ = 0;
  double last_ = 0;
};

}  // namespace

void start_web_shell(const PageOptions& options) {
  static std::optional<WebShell> shell;  // lives as long as the page
  shell.emplace(options);
  emscripten_set_main_loop_arg([](void* s) { static_cast<WebShell*>(s)->frame(); }, &*shell, 0, false);
}

}  // namespace cglab::web
