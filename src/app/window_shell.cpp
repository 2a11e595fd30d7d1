// The interactive shell (see window_shell.h).
#include "app/window_shell.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/docked_panel.h"
#include "app/lab_registry.h"
#include "core/image.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "gl/window.h"
#include "labs/panel.h"

namespace cglab {

namespace {

class Shell {
 public:
  explicit Shell(const ShellOptions& options) : options_(options), window_(options.width, options.height, "cglab") {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_.native_handle(), true);
    ImGui_ImplOpenGL2_Init();
    if (!options.record_path.empty()) recorder_.emplace(options.record_path);
    window_.on_key = [this](const std::string& key) { key_pressed(key); };
    window_.on_mouse = [this](const MouseEvent& e) {
      // Only what happens over the view reaches the lab: not the panel, not an overlay window
      // (WantCaptureMouse is last frame's answer, so the docked panel's area is checked too).
      if (lab_ && !ImGui::GetIO().WantCaptureMouse && (e.x < view_width_ || e.type == MouseEvent::Type::Release)) lab_->mouse(e);
    };
    if (!options.initial_lab.empty()) {
      open_lab(options.initial_lab);
      for (const auto& s : options.set) lab_->controls().set(s);
      for (const auto& list : options.input) lab_->controls().invoke_all(list);
    }
  }

  ~Shell() {
    close_lab();
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }

  int run() {
    double last = window_.time();
    std::size_t next_replay = 0;
    while (!window_.should_close()) {
      const bool busy = (lab_ && lab_->animating()) || next_replay < options_.replay.size() || options_.max_frames > 0;
      waiting_ = !busy && idle_frames_ > 2;
      window_.process_events(waiting_);
      while (next_replay < options_.replay.size() && options_.replay[next_replay].frame <= frame_ && lab_)
        apply_replay_event(options_.replay_path, lab_->controls(), options_.replay[next_replay++]);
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
  void open_lab(const std::string& name) {
    close_lab();
    lab_ = create_lab(name);
    lab_name_ = name;
    lab_->setup();
    lab_->controls().set_observer([this](const std::string& event) {
      if (recorder_) recorder_->record({frame_, event});
    });
    window_.set_title("cglab — " + std::string(find_lab(name)->title));
    idle_frames_ = 0;
  }
  void close_lab() {
    if (!lab_) return;
    lab_->teardown();
    lab_.reset();
    lab_name_.clear();
    window_.set_title("cglab");
  }

  void key_pressed(const std::string& key) {
    idle_frames_ = 0;
    if (key == "Ctrl+Q") {  // quits from anywhere, even while a panel widget has the keyboard
      window_.request_close();
      return;
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard || io.WantTextInput) return;
    if (key == "F1" || key == "?") { show_help_ = !show_help_; return; }
    if (key == "F12") { screenshot_requested_ = true; return; }
    if (key == "F2") { show_panel_ = !show_panel_; return; }
    if (key == "Escape") {
      if (show_help_) show_help_ = false;
      else if (lab_) close_lab();
      else window_.request_close();  // Esc in the launcher quits
      return;
    }
    if (!lab_) {
      launcher_key(key);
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

  // The launcher from the keyboard: 1–5 open a lab, Up/Down choose one, Enter opens it.
  void launcher_key(const std::string& key) {
    const auto list = labs();
    const int count = static_cast<int>(list.size());
    if (key.size() == 1 && key[0] >= '1' && key[0] < '1' + count) {
      const LabInfo& info = list[static_cast<std::size_t>(key[0] - '1')];
      if (info.create) open_lab(info.name);
    } else if (key == "Down" || key == "Up") {
      launcher_choice_ = (launcher_choice_ + (key == "Down" ? 1 : count - 1)) % count;
    } else if (key == "Enter" && list[static_cast<std::size_t>(launcher_choice_)].create) {
      open_lab(list[static_cast<std::size_t>(launcher_choice_)].name);
    }
  }

  void render_frame(double dt) {
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    // Tab belongs to the labs (flight: the other helicopter) unless a text field is being edited:
    // ImGui would otherwise also move keyboard focus into the panel, where later keys edit sliders.
    ImGuiIO& io = ImGui::GetIO();
    if (!io.WantTextInput && io.KeyMap[ImGuiKey_Tab] >= 0) io.KeysDown[io.KeyMap[ImGuiKey_Tab]] = false;
    ImGui::NewFrame();
    const auto [width, height] = window_.framebuffer_size();
    glViewport(0, 0, width, height);
    if (lab_) {
      // The view gets the window left of the docked panel: nothing of it lies under the panel.
      const DockLayout layout = dock_layout(width, height, show_panel_, panel_width_);
      view_width_ = layout.view_width;
      lab_->update(dt);
      glViewport(0, 0, layout.view_width, layout.view_height);
      lab_->draw(layout.view_width, layout.view_height);
      if (show_panel_) panel_width_ = draw_docked_panel(*lab_, find_lab(lab_name_)->title, width, height, layout.panel_width, &message_);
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
      char stamp[32];
      const std::time_t t = std::time(nullptr);
      std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
      save_screenshot("screenshots/cglab-" + (lab_ ? lab_name_ : std::string("launcher")) + "-" + stamp + ".png");
    }
    ++idle_frames_;
  }

  void save_screenshot(const std::string& path) {
    const auto [width, height] = window_.framebuffer_size();
    try {
      write_png(path, gl::read_pixels(width, height));
      message_ = "saved " + path;
    } catch (const std::exception& e) {
      message_ = e.what();
    }
    std::fprintf(stderr, "cglab: %s\n", message_.c_str());
  }

  void launcher() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.45f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0));
    ImGui::Begin("cglab - a computer-graphics lab", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
    ImGui::TextWrapped("Choose a lab (click, 1-5, or Up/Down and Enter). Each follows one programming assignment of the course; "
                       "F1 shows its keys, Esc comes back here; Esc here or Ctrl+Q quits.");
    ImGui::Separator();
    int index = 0;
    for (const LabInfo& info : labs()) {
      ImGui::PushID(info.name);
      const bool built = info.create != nullptr;
      const bool chosen = index == launcher_choice_;
      if (!built) ImGui::BeginDisabled();
      if (chosen) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      const std::string label = std::to_string(++index) + "  " + info.title;
      if (ImGui::Button(label.c_str(), ImVec2(180, 0))) open_lab(info.name);
      if (chosen) ImGui::PopStyleColor();
      if (!built) ImGui::EndDisabled();
      ImGui::SameLine();
      ImGui::TextWrapped("%s%s", info.description, built ? "" : "  (coming)");
      ImGui::PopID();
    }
    ImGui::Separator();
    if (ImGui::Button("Quit  (Ctrl+Q)", ImVec2(180, 0))) window_.request_close();
    ImGui::End();
  }

  void stats_overlay() {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.55f);
    ImGui::Begin("##stats", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove);
    const ImGuiIO& io = ImGui::GetIO();
    const std::size_t n = std::min(frame_count_, frame_times_.size());
    float latest = n ? frame_times_[(frame_count_ - 1) % frame_times_.size()] : 0.0f, worst = 1.0f;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, frame_times_[i]);
    if (waiting_)
      ImGui::Text("idle (waiting for input)  last frame %.2f ms   F1 help  F12 screenshot%s", latest, lab_ ? "  Esc launcher" : "  Esc quit");
    else
      ImGui::Text("%.0f fps  %.2f ms/frame work   F1 help  F12 screenshot%s", io.Framerate, latest, lab_ ? "  Esc launcher" : "  Esc quit");
    // Scaled to the slowest frame shown, so both a 2 ms and a 200 ms lab read clearly.
    char scale[48];
    std::snprintf(scale, sizeof scale, "frame work, 0-%.0f ms", std::ceil(worst * 1.25f));
    ImGui::PlotLines("##frametimes", frame_times_.data(), static_cast<int>(n), n < frame_times_.size() ? 0 : static_cast<int>(frame_count_ % frame_times_.size()),
                     scale, 0.0f, std::ceil(worst * 1.25f), ImVec2(300, 40));
    if (lab_) {
      const std::string status = lab_->status();
      if (!status.empty()) ImGui::TextUnformatted(status.c_str());
    }
    // Messages (saved screenshots, errors from actions) stay 4 s, then fade out over 1 s.
    if (message_ != shown_message_) shown_message_ = message_, message_since_ = window_.time();
    const double age = window_.time() - message_since_;
    if (!message_.empty() && age < 5.0) {
      const float alpha = static_cast<float>(std::clamp(5.0 - age, 0.0, 1.0));
      ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, alpha), "%s", message_.c_str());
      idle_frames_ = 0;  // keep drawing until the message has faded
    }
    ImGui::End();
  }

  void help_overlay() {
    ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    // Never taller or wider than the window: the help scrolls instead (flight's list is long).
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.92f, display.y * 0.9f));
    ImGui::Begin("Help (F1 or ? to close)", &show_help_, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::TextUnformatted("Global keys:  F1 / ?  this help    F2  panel on/off    F12  screenshot to screenshots/    Esc  back to the launcher    Ctrl+Q  quit");
    ImGui::Separator();
    if (lab_) {
      ImGui::Text("%s - keys and actions", find_lab(lab_name_)->title);
      draw_key_help(lab_->controls());
    } else {
      ImGui::TextUnformatted("Click a lab in the launcher to open it.");
    }
    ImGui::End();
  }

  ShellOptions options_;
  gl::Window window_;
  std::unique_ptr<Lab> lab_;
  std::string lab_name_;
  std::optional<ReplayRecorder> recorder_;  // --record: every event written as it happens
  long long frame_ = 0;
  int idle_frames_ = 0;
  bool show_help_ = false;
  bool show_panel_ = true;
  int launcher_choice_ = 0;
  int panel_width_ = kDefaultPanelWidth;
  int view_width_ = 1 << 30;  // of the last frame, in framebuffer pixels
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
    for (int frame = 0; frame < info.gallery_frames; ++frame) {
      lab->update(1.0 / 60.0);
      glViewport(0, 0, width, height);
      lab->draw(width, height);
    }
    glFinish();
    const std::string path = directory + "/" + info.name + ".png";
    write_png(path, gl::read_pixels(width, height));
    lab->teardown();
    written.push_back(path);
  }
  return written;
}

}  // namespace cglab
