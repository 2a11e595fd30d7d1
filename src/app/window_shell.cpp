// The interactive shell (see window_shell.h).
#include "app/window_shell.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "app/docked_panel.h"
#include "app/lab_about.h"
#include "app/lab_frames.h"
#include "app/lab_registry.h"
#include "app/launcher_input.h"
#include "app/mouse_routing.h"
#include "app/window_settings.h"
#include "core/image.h"
#include "core/user_folders.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "gl/window.h"
#include "labs/panel.h"

namespace cglab {

namespace {

class Shell {
 public:
  explicit Shell(const ShellOptions& options)
      // A scripted run (--frames) neither reads nor writes the remembered layout: its pictures must
      // not depend on how the user last left the window, nor change it.
      : options_(options),
        settings_path_(options.max_frames > 0 ? std::string() : default_window_settings_path()),
        settings_(settings_path_.empty() ? WindowSettings{} : load_window_settings(settings_path_)),
        window_(options.size_given ? options.width : settings_.width,
                options.size_given ? options.height : settings_.height, "cglab") {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder (window.conf keeps the layout)
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_.native_handle(), true);
    ImGui_ImplOpenGL2_Init();
    show_panel_ = settings_.panel_shown;
    panel_width_ = settings_.panel_width;
    set_panel_memory(&settings_.open_sections);
    if (!options.record_path.empty()) recorder_.emplace(options.record_path);
    window_.on_key = [this](const std::string& key) { key_pressed(key); };
    window_.on_mouse = [this](const MouseEvent& e) {
      idle_frames_ = 0;
      pending_mouse_.push_back(e);
    };
    if (!options.initial_lab.empty()) {
      open_lab(options.initial_lab, options.replay, options.replay_path);
      for (const auto& s : options.set) lab_->controls().set(s);
      for (const auto& list : options.input) lab_->controls().invoke_all(list);
    }
  }

  ~Shell() {
    opened_.reset();  // the labs' teardown, while the GL context is still current
    const auto [width, height] = window_.framebuffer_size();
    settings_.width = width, settings_.height = height;
    settings_.panel_width = panel_width_, settings_.panel_shown = show_panel_;
    if (!settings_path_.empty()) save_window_settings(settings_path_, settings_);
    set_panel_memory(nullptr);
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }

  int run() {
    double last = window_.time();
    while (!window_.should_close()) {
      const bool busy =
          (lab_ && lab_->animating()) || (frames_ && frames_->replay_pending()) || options_.max_frames > 0;
      waiting_ = !busy && idle_frames_ > 2;
      window_.process_events(waiting_);
      if (frames_) frames_->begin(frame_, &pointer_);
      const double now = window_.time();
      const double dt = now - last;
      last = now;
      render_frame(dt);
      ++frame_;
      if (options_.max_frames > 0 && frame_ >= options_.max_frames) {
        if (!options_.screenshot_path.empty()) save_screenshot(options_.screenshot_path);
        window_.request_close();
      }
      window_.swap_buffers();
      // The readout's frame time is the work of a frame (update, draw, panel, swap), not the time
      // spent waiting for the next event while the lab is idle.
      frame_times_[frame_count_ % frame_times_.size()] = static_cast<float>((window_.time() - now) * 1000.0);
      ++frame_count_;
    }
    return 0;
  }

 private:
  void open_lab(const std::string& name, std::vector<ReplayEvent> replay = {}, const std::string& replay_path = {}) {
    const bool initial = name == options_.initial_lab && options_.initial_context;
    OpenedLabs::Opened& opened = opened_->open(
        name, std::move(replay), replay_path,
        [this](OpenedLabs::Opened& o) {
          if (recorder_) o.frames->record_to(&*recorder_, &frame_);
        },
        initial ? &*options_.initial_context : nullptr);
    lab_ = opened.lab.get();
    frames_ = opened.frames.get();
    lab_name_ = name;
    window_.set_title("cglab — " + std::string(find_lab(name)->title));
    idle_frames_ = 0;
  }
  // Back to the launcher; the lab stays as it is, for when it is opened again.
  void close_lab() {
    lab_ = nullptr;
    frames_ = nullptr;
    lab_name_.clear();
    window_.set_title("cglab");
  }

  // This frame's mouse events, routed now that ImGui has seen the pointer (app/mouse_routing.h).
  void route_mouse() {
    for (const MouseEvent& e : pending_mouse_) mouse(e);
    pending_mouse_.clear();
  }

  void mouse(const MouseEvent& e) {
    const bool wants = ImGui::GetIO().WantCaptureMouse;
    const bool over_view = mouse_over_view(e, wants, view_width_);
    if (lab_ && mouse_reaches_view(e, wants, view_width_)) lab_->mouse(e);
    // Over the panel, the left button's presses, releases and drags are recorded at panel
    // coordinates (ImGui's: y down from the window's top), so a replay can press the same button.
    if (!frames_ || over_view || e.button != 0 || e.type == MouseEvent::Type::Scroll) return;
    if (e.type == MouseEvent::Type::Move && !left_down_over_panel_) return;
    if (e.type == MouseEvent::Type::Press) left_down_over_panel_ = true;
    if (e.type == MouseEvent::Type::Release) left_down_over_panel_ = false;
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const auto [width, height] = window_.framebuffer_size();
    PanelMouse m;
    m.type = e.type == MouseEvent::Type::Press     ? PanelMouse::Type::Press
             : e.type == MouseEvent::Type::Release ? PanelMouse::Type::Release
                                                   : PanelMouse::Type::Move;
    m.x = static_cast<float>(e.x) / std::max(scale.x, 1e-3f);
    m.y = static_cast<float>(height - e.y) / std::max(scale.y, 1e-3f);
    (void)width;
    frames_->record_panel_mouse(m);
  }

  void key_pressed(const std::string& key) {
    idle_frames_ = 0;
    if (key == "Ctrl+Q") {  // quits from anywhere, even while a panel widget has the keyboard
      window_.request_close();
      return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard || io.WantTextInput) return;
    if (key == "F1" || key == "?") {
      show_help_ = !show_help_;
      return;
    }
    if (key == "F12") {
      screenshot_requested_ = true;
      return;
    }
    if (key == "Ctrl+S") {
      save_view_requested_ = lab_ != nullptr;
      return;
    }
    if (key == "F2") {
      show_panel_ = !show_panel_;
      return;
    }
    if (key == "Escape" && (show_help_ || lab_)) {
      if (show_help_)
        show_help_ = false;
      else
        close_lab();
      return;
    }
    if (!lab_) {
      launcher_key(key);  // Esc in the launcher quits
      return;
    }
    if (const Action* a = lab_->controls().find_action_by_key(key)) {
      try {
        lab_->controls().invoke(a->name);
      } catch (const std::exception& e) {
        message_ = e.what();
      }
    }
  }

  // The launcher from the keyboard (app/launcher_input.h): a number opens a lab, Up/Down choose one,
  // Enter opens it, Esc quits.
  void launcher_key(const std::string& key) {
    const LauncherAction action = launcher_action(key, labs().size(), launcher_choice_);
    switch (action.kind) {
      case LauncherAction::Kind::Open:
        open_lab(labs()[action.lab].name);
        break;
      case LauncherAction::Kind::Select:
        launcher_choice_ = action.lab;
        break;
      case LauncherAction::Kind::Quit:
        window_.request_close();
        break;
      case LauncherAction::Kind::Nothing:
        break;
    }
  }

  void render_frame(double dt) {
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    pointer_.feed();  // replayed panel clicks (none: the real mouse)
    // Tab belongs to the labs (flight: the other helicopter) unless a text field is being edited:
    // ImGui would otherwise also move keyboard focus into the panel, where later keys edit sliders.
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput && io.KeyMap[ImGuiKey_Tab] >= 0) io.KeysDown[io.KeyMap[ImGuiKey_Tab]] = false;
    ImGui::NewFrame();
    const auto [width, height] = window_.framebuffer_size();
    glViewport(0, 0, width, height);
    // The view gets the window left of the docked panel: nothing of it lies under the panel.
    const DockLayout layout = dock_layout(width, height, show_panel_, panel_width_);
    view_width_ = lab_ ? layout.view_width : width;
    route_mouse();
    if (lab_) {
      try {  // a lab that fails mid-frame says why in the panel; the session goes on (as in the page)
        frames_->step(dt, layout);
      } catch (const std::exception& e) {
        message_ = e.what();
      }
      if (save_view_requested_) save_view(layout);
      if (show_panel_) {
        set_panel_scope(lab_name_);
        PanelMenu menu;
        panel_width_ = frames_->panel(find_lab(lab_name_)->title, width, height, layout.panel_width, &message_, &menu);
        menu_chosen(menu);
      }
    } else {
      glClearColor(0.11f, 0.12f, 0.14f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      launcher();
    }
    stats_overlay();
    if (show_help_) help_overlay();
    ImGui::Render();
    // ImGui's GL2 backend sets its own state; the lab sets all of its own each frame.
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    if (screenshot_requested_) {
      screenshot_requested_ = false;
      std::filesystem::create_directories("screenshots");
      save_screenshot("screenshots/cglab-" + (lab_ ? lab_name_ : std::string("launcher")) + "-" + time_stamp() +
                      ".png");
    }
    ++idle_frames_;
  }

  // The panel's menu: the same requests as the keys (a saved image is read next frame, before the
  // panel is drawn over the view).
  void menu_chosen(const PanelMenu& menu) {
    if (menu.save_image) save_view_requested_ = true;
    if (menu.screenshot) screenshot_requested_ = true;
    if (menu.toggle_panel) show_panel_ = false;
    if (menu.help) show_help_ = true;
    if (menu.quit) window_.request_close();
    if (menu.launcher) close_lab();
  }

  static std::string time_stamp() {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    return stamp;
  }

  // "Save image": the lab's view alone, at the framebuffer's full resolution, read before the
  // panel and overlays are drawn over the frame; into pictures_folder() (user_folders.h).
  void save_view(const DockLayout& layout) {
    save_view_requested_ = false;
    try {
      const std::filesystem::path folder = pictures_folder();
      std::filesystem::create_directories(folder);
      std::string path = (folder / ("cglab-" + lab_name_ + "-" + time_stamp() + ".png")).string();
      for (int n = 2; std::filesystem::exists(path); ++n)
        path = (folder / ("cglab-" + lab_name_ + "-" + time_stamp() + "-" + std::to_string(n) + ".png")).string();
      glFinish();
      write_png(path, gl::read_pixels(layout.view_width, layout.view_height));
      message_ = "image saved to " + path;
    } catch (const std::exception& e) {
      message_ = std::string("image not saved: ") + e.what();
    }
    std::fprintf(stderr, "cglab: %s\n", message_.c_str());
  }

  void save_screenshot(const std::string& path) {
    const auto [width, height] = window_.framebuffer_size();
    try {
      write_png(path, gl::read_pixels(width, height));
      message_ = "saved " + std::filesystem::absolute(path).string();  // wherever the window was started from
    } catch (const std::exception& e) {
      message_ = e.what();
    }
    std::fprintf(stderr, "cglab: %s\n", message_.c_str());
  }

  void launcher() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.45f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0));
    ImGui::Begin("cglab - a computer-graphics lab", nullptr,
                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped(
        "Choose a lab (click, %s, or Up/Down and Enter). Each follows one programming assignment of the course; "
        "F1 shows its keys, Esc comes back here; Esc here or Ctrl+Q quits.",
        launcher_number_keys(labs().size()).c_str());
    ImGui::Separator();
    std::size_t index = 0;
    for (const LabInfo& info : labs()) {
      ImGui::PushID(info.name);
      const bool chosen = index == launcher_choice_;
      if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      const std::string label = std::to_string(++index) + "  " + info.title;
      if (ImGui::Button(label.c_str(), ImVec2(180, 0))) open_lab(info.name);
      if (chosen) ImGui::PopStyleColor();
      ImGui::SameLine();
      ImGui::TextWrapped("%s", info.description);
      ImGui::PopID();
    }
    ImGui::Separator();
    if (ImGui::Button("Quit  (Ctrl+Q)", ImVec2(180, 0))) window_.request_close();
    ImGui::End();
  }

  void stats_overlay() {
    // Over the view only, never reaching under the panel: as wide as the view allows (docked_panel.h).
    const float wide = overlay_width(view_width_ / std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1e-3f));
    ImGui::SetNextWindowPos(ImVec2(kOverlayMargin, kOverlayMargin), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(wide, ImGui::GetIO().DisplaySize.y));
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##stats", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
    const ImGuiIO& io = ImGui::GetIO();
    const std::size_t n = std::min(frame_count_, frame_times_.size());
    float latest = n ? frame_times_[(frame_count_ - 1) % frame_times_.size()] : 0.0f, worst = 1.0f;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, frame_times_[i]);
    ImGui::PushTextWrapPos(wide - 2 * ImGui::GetStyle().WindowPadding.x);
    if (waiting_)
      ImGui::TextWrapped("idle (waiting for input)  last frame %.2f ms   F1 help  F12 screenshot%s", latest,
                         lab_ ? "  Esc launcher" : "  Esc quit");
    else
      ImGui::TextWrapped("%.0f fps  %.2f ms/frame work   F1 help  F12 screenshot%s", io.Framerate, latest,
                         lab_ ? "  Esc launcher" : "  Esc quit");
    // Scaled to the slowest frame shown, so both a 2 ms and a 200 ms lab read clearly.
    char scale[48];
    std::snprintf(scale, sizeof scale, "frame work, 0-%.0f ms", std::ceil(worst * 1.25f));
    ImGui::PlotLines("##frametimes", frame_times_.data(), static_cast<int>(n),
                     n < frame_times_.size() ? 0 : static_cast<int>(frame_count_ % frame_times_.size()), scale, 0.0f,
                     std::ceil(worst * 1.25f),
                     ImVec2(std::min(300.0f, wide - 2 * ImGui::GetStyle().WindowPadding.x), 40));
    if (lab_) {
      const std::string status = lab_->status();
      if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
    }
    // Messages (saved screenshots, errors from actions) stay 4 s, then fade out over 1 s.
    if (message_ != shown_message_) shown_message_ = message_, message_since_ = window_.time();
    const double age = window_.time() - message_since_;
    if (!message_.empty() && age < 5.0) {
      const float alpha = static_cast<float>(std::clamp(5.0 - age, 0.0, 1.0));
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.4f, alpha));
      ImGui::TextWrapped("%s", message_.c_str());
      ImGui::PopStyleColor();
      idle_frames_ = 0;  // keep drawing until the message has faded
    }
    ImGui::PopTextWrapPos();
    ImGui::End();
  }

  void help_overlay() {
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    // Never taller or wider than the window: the help scrolls instead (flight's list is long).
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.92f, display.y * 0.9f));
    ImGui::Begin("Help (F1 or ? to close)", &show_help_,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped(
        "Global keys:  F1 / ?  this help    F2  panel on/off    Ctrl+S  save the view as an image (to %s)    F12  "
        "screenshot of the window "
        "to screenshots/    Esc  back to the launcher    Ctrl+Q  quit",
        pictures_folder().string().c_str());
    ImGui::Separator();
    if (!lab_) {
      ImGui::Text("Click a lab in the launcher (or press %s) to open it.", launcher_number_keys(labs().size()).c_str());
    } else if (ImGui::BeginTabBar("help")) {
      if (ImGui::BeginTabItem("Keys and mouse")) {
        ImGui::Text("%s - keys and actions", find_lab(lab_name_)->title);
        draw_key_help(lab_->controls());
        ImGui::EndTabItem();
      }
      const std::string_view about = lab_about(lab_name_);
      if (!about.empty() && ImGui::BeginTabItem("About this assignment")) {
        ImGui::PushTextWrapPos(std::min(display.x * 0.85f, 900.0f));
        ImGui::TextUnformatted(about.data(), about.data() + about.size());
        ImGui::PopTextWrapPos();
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
    ImGui::End();
  }

  ShellOptions options_;
  std::string settings_path_;
  WindowSettings settings_;
  gl::Window window_;
  std::optional<OpenedLabs> opened_{std::in_place};
  Lab* lab_ = nullptr;           // the one shown, of opened_; null in the launcher
  LabFrames* frames_ = nullptr;  // its frame loop
  std::string lab_name_;
  PanelPointer pointer_;
  bool left_down_over_panel_ = false;
  std::vector<MouseEvent> pending_mouse_;  // this frame's, until route_mouse()
  bool save_view_requested_ = false;
  std::optional<ReplayRecorder> recorder_;  // --record: every event written as it happens
  long long frame_ = 0;
  int idle_frames_ = 0;
  bool show_help_ = false;
  bool show_panel_ = true;
  std::size_t launcher_choice_ = 0;
  int panel_width_ = kDefaultPanelWidth;
  int view_width_ = 1 << 30;  // of this frame, in framebuffer pixels
  bool screenshot_requested_ = false;
  std::string message_, shown_message_;
  double message_since_ = 0;
  bool waiting_ = false;  // this frame waited for an event (the lab is idle)
  std::array<float, 120> frame_times_{};
  std::size_t frame_count_ = 0;
};

}  // namespace

int run_window_shell(const ShellOptions& options) {
  Shell shell(options);
  return shell.run();
}

std::vector<std::string> render_gallery(const std::string& directory, int width, int height) {
  std::filesystem::create_directories(directory);
  std::vector<std::string> written;
  gl::HeadlessContext context(width, height);
  for (const LabInfo& info : labs()) {
    if (!info.create) continue;
    auto lab = info.create(app_lab_context());
    lab->setup();
    lab->set_offline(true);
    lab->controls().invoke_all(info.gallery_input);
    LabFrames frames(*lab, {}, {}, false);
    HeadlessRun run;
    run.width = width, run.height = height, run.frames = info.gallery_frames;
    run_headless_frames(run, frames);
    const std::string path = directory + "/" + info.name + ".png";
    write_png(path, gl::read_pixels(width, height));
    lab->teardown();
    written.push_back(path);
  }
  return written;
}

}  // namespace cglab
