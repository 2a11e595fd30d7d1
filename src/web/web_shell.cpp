// See web_shell.h. One frame per browser animation frame: events (GLFW's callbacks, queued) and
// the files chosen in the browser's picker (web_files.h) → the shell's frame (app/lab_shell.h: the
// input, the lab's update with the measured dt, its draw left of the docked panel, panel,
// launcher, overlays) → F12's screenshot, downloaded → swap.
#include "web/web_shell.h"

#include <emscripten.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_host.h"
#include "app/lab_shell.h"
#include "core/image.h"
#include "gl/gl.h"
#include "gl/window.h"
#include "labs/panel.h"
#include "labs/ui_fonts.h"
#include "web/web_files.h"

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
    // The panel's Open… and Save As… through the browser (web_files.h), not the built-in chooser.
    set_file_chooser_handler([this](Controls& controls, const Action& action) {
      const std::string message = handle_file_action(shell_->lab_name(), controls, action);
      if (!message.empty()) shell_->say(message);
      return true;
    });
    if (!options.lab.empty()) {
      LabHost& host = shell_->open_lab(options.lab);
      for (const auto& s : options.set) host.controls().set(s);
      for (const auto& list : options.input) host.controls().invoke_all(list);
    }
    last_ = window_.time();
  }

  void frame() {
    window_.process_events(false);
    open_chosen_files();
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
    std::vector<PanelItem> items;
    set_panel_item_log(&items);  // where this frame's panel drew its buttons (cglab_web_panel_items)
    shell_->frame(dt, width, height);
    set_panel_item_log(nullptr);
    panel_items_ = std::move(items);
    ImGui::Render();
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (shell_->take_screenshot_request()) save_screenshot(width, height);
    window_.swap_buffers();
    shell_->frame_done(static_cast<float>((window_.time() - now) * 1000.0), false);
    ++frame_;
    if (shell_->message() != reported_) reported_ = shell_->message(), report_to_page("message", reported_.c_str());
  }

  LabShell& lab_shell() { return *shell_; }
  const std::vector<PanelItem>& panel_items() const { return panel_items_; }

 private:
  ShellPlatform platform() {
    ShellPlatform p;
    p.desktop = false;
    p.time = [this] { return window_.time(); };
    p.lab_shown = [](const std::string& lab) { report_to_page("lab", lab.c_str()); };
    p.save_view = [this](const LabHost& host, const DockLayout& layout) {
      // The window's "Save image": the view alone, before the panel is drawn over it.
      try {
        const std::string name = picture_name(shell_->lab_name());
        download(name, encode_png(host.read_view(layout)), "image/png");
        shell_->say("image " + name + " saved (your browser's downloads)");
      } catch (const std::exception& e) {
        shell_->say(std::string("image not saved: ") + e.what());
      }
    };
    p.first_opened = [](LabHost& host) {
      // Every change through Controls — panel, key or URL — reaches the page too (tests/web read it).
      host.controls().set_observer([](const std::string& event) { report_to_page("event", event.c_str()); });
    };
    return p;
  }

  // F12: the whole canvas as the user sees it (panel and overlays), as the window's screenshot.
  void save_screenshot(int width, int height) {
    try {
      const std::string name = picture_name(shell_->lab_name());
      download(name, encode_png(gl::read_pixels(width, height)), "image/png");
      shell_->say("screenshot " + name + " saved (your browser's downloads)");
    } catch (const std::exception& e) {
      shell_->say(e.what());
    }
  }

  // A file chosen in the browser's picker: the lab's file action on it, as the window's chooser
  // runs it once a file is chosen there (its error is the message the window shows).
  void open_chosen_files() {
    for (const ChosenFile& file : take_chosen_files()) {
      LabHost* host = shell_->host();
      if (!host || file.lab != shell_->lab_name()) continue;  // the lab it was chosen for is gone
      try {
        host->controls().invoke(file.action + ":" + file.path);
      } catch (const std::exception& e) {
        shell_->say(e.what());
      }
    }
  }

  gl::Window window_;
  std::optional<LabShell> shell_;  // its labs torn down before the window's context goes
  std::string reported_;
  std::vector<PanelItem> panel_items_;
  long long frame_ = 0;
  double last_ = 0;
};

std::optional<WebShell>& the_shell() {
  static std::optional<WebShell> shell;  // lives as long as the page
  return shell;
}

}  // namespace

void start_web_shell(const PageOptions& options) {
  std::optional<WebShell>& shell = the_shell();
  shell.emplace(options);
  emscripten_set_main_loop_arg([](void* s) { static_cast<WebShell*>(s)->frame(); }, &*shell, 0, false);
}

}  // namespace cglab::web

// The shown lab's parameters, KEY=VALUE a line (tests/web: a reopened lab keeps its state).
extern "C" EMSCRIPTEN_KEEPALIVE const char* cglab_web_parameters() {
  static std::string text;
  text.clear();
  auto& shell = cglab::web::the_shell();
  cglab::LabHost* host = shell ? shell->lab_shell().host() : nullptr;
  if (!host) return "";
  const cglab::Controls& controls = host->controls();
  const std::vector<std::string> values = controls.values();
  for (std::size_t i = 0; i < values.size() && i < controls.parameters().size(); ++i)
    text += controls.parameters()[i].key + "=" + values[i] + "\n";
  return text.c_str();
}

// Where the last frame's panel drew each button and checkbox, "ID X,Y" a line, as `cglab shot
// --panel-items` writes them (tests/web click the page's own buttons: its font wraps rows of
// buttons elsewhere than the desktop's).
extern "C" EMSCRIPTEN_KEEPALIVE const char* cglab_web_panel_items() {
  static std::string text;
  text.clear();
  auto& shell = cglab::web::the_shell();
  if (!shell) return "";
  for (const cglab::PanelItem& item : shell->panel_items())
    text += item.id + " " + std::to_string(item.x) + "," + std::to_string(item.y) + "\n";
  return text.c_str();
}
