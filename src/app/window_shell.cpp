// The interactive shell (see window_shell.h).
#include "app/window_shell.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl2.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/docked_panel.h"
#include "app/lab_about.h"
#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_shell.h"
#include "app/window_settings.h"
#include "core/image.h"
#include "core/output_file.h"
#include "core/user_folders.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "gl/window.h"
#include "labs/panel.h"
#include "labs/ui_fonts.h"
#include "video/video_encoder.h"

namespace cglab {

namespace {

// The desktop's surface (a GLFW window) and loop driver (a blocking loop that waits for input
// while the lab is idle), around the shared shell and its lab hosts (app/lab_shell.h).
class Shell {
 public:
  explicit Shell(const ShellOptions& options)
      // A scripted run (--frames) neither reads nor writes the remembered layout: its pictures must
      // not depend on how the user last left the window, nor change it.
      : options_(options),
        settings_path_(options.max_frames > 0 ? std::string() : default_window_settings_path()),
        settings_(settings_path_.empty() ? WindowSettings{} : load_window_settings(settings_path_)),
        window_(options.size_given ? options.width : settings_.width,
                options.size_given ? options.height : settings_.height, "cglab"),
        shell_(std::in_place, platform(), settings_.panel_shown, settings_.panel_width) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder (window.conf keeps the layout)
    ImGui::StyleColorsDark();
    install_ui_fonts(window_.ui_scale());
    ImGui_ImplGlfw_InitForOpenGL(window_.native_handle(), true);
    ImGui_ImplOpenGL2_Init();
    set_panel_memory(&settings_.open_sections);
    if (!options.record_path.empty()) recorder_.emplace(options.record_path);
    // Keys and mouse events wait in one queue, in the order they came, until the frame has given
    // ImGui its new state (app/lab_shell.h).
    window_.on_key = [this](const std::string& key) { shell_->queue(UserInput{true, key, {}}); };
    window_.on_mouse = [this](const MouseEvent& e) { shell_->queue(UserInput{false, {}, e}); };
    if (!options.initial_lab.empty()) {
      // Recorded from here on: the session's --set and --input are its first events.
      LabHost& host =
          shell_->open_lab(options.initial_lab, options.initial_context ? &*options.initial_context : nullptr);
      host.play(options.replay, options.replay_path);
      if (options.fixed_step) host.set_offline(true);
      for (const auto& s : options.set) host.controls().set(s);
      for (const auto& list : options.input) host.controls().invoke_all(list);
    }
    if (options.show_about) shell_->show_help(true);
  }

  ~Shell() {
    shell_.reset();  // the labs' teardown, while the GL context is still current
    const auto [width, height] = window_.framebuffer_size();
    settings_.width = width, settings_.height = height;
    settings_.panel_width = panel_width_, settings_.panel_shown = panel_shown_;
    if (!settings_path_.empty()) save_window_settings(settings_path_, settings_);
    set_panel_memory(nullptr);
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }

  int run() {
    double last = window_.time();
    while (!window_.should_close()) {
      const bool waits = !shell_->busy() && options_.max_frames <= 0 && !video_;  // a video's frames keep coming
      window_.process_events(waits);
      shell_->begin(frame_);
      const double now = window_.time();
      // --fixed-step: 1/60 s a frame, as `cglab shot` steps, so that a recording replays exactly;
      // a video's frames, recording, are 1/kVideoFps s apart whatever the frame took (a deterministic video).
      const double dt = video_ ? 1.0 / kVideoFps : options_.fixed_step ? 1.0 / 60.0 : now - last;
      last = now;
      render_frame(dt);
      if (options_.max_frames > 0 && frame_ + 1 >= options_.max_frames) {
        if (!options_.screenshot_path.empty()) save_screenshot(options_.screenshot_path);
        window_.request_close();
      }
      window_.swap_buffers();
      shell_->frame_done(static_cast<float>((window_.time() - now) * 1000.0), waits);
      ++frame_;
    }
    stop_video("");
    finish();
    return 0;
  }

 private:
  ShellPlatform platform() {
    ShellPlatform p;
    p.desktop = true;
    p.time = [this] { return window_.time(); };
    p.quit = [this] { window_.request_close(); };
    p.lab_shown = [this](const std::string& lab) {
      window_.set_title(lab.empty() ? std::string("cglab") : "cglab — " + std::string(find_lab(lab)->title));
    };
    p.first_opened = [this](LabHost& host) {
      if (recorder_) host.record_to(&*recorder_, &frame_);
    };
    p.about = [](std::string_view lab) { return lab_about(lab); };
    p.save_view = [this](const LabHost& host, const DockLayout& layout) { save_view(host, layout); };
    p.view_drawn = [this](const LabHost& host, const DockLayout& layout) { record_view(host, layout); };
    return p;
  }

  void render_frame(double dt) {
    // Moved to a monitor of another content scale: the fonts again at its size (labs/ui_fonts.h).
    if (update_ui_fonts(window_.ui_scale())) ImGui_ImplOpenGL2_DestroyFontsTexture();
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    shell_->prepare_imgui();
    ImGui::NewFrame();
    const auto [width, height] = window_.framebuffer_size();
    shell_->frame(dt, width, height);
    if (video_ && !shell_->host()) stop_video("recording stopped: the lab was closed; ");
    if (video_) recording_mark(width, height);
    ImGui::Render();
    // ImGui's GL2 backend sets its own state; the lab sets all of its own each frame.
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    panel_shown_ = shell_->panel_shown(), panel_width_ = shell_->panel_width();
    if (shell_->take_screenshot_request()) {
      std::filesystem::create_directories("screenshots");
      const std::string lab = shell_->lab_name().empty() ? std::string("launcher") : shell_->lab_name();
      save_screenshot("screenshots/cglab-" + lab + "-" + time_stamp() + ".png");
    }
  }

  // The session is over: the recording's end, and --inspect's state of the lab shown.
  void finish() {
    if (recorder_) recorder_->finish(frame_ - 1);
    if (!options_.inspect_path.empty() && shell_->host())
      write_output_file(options_.inspect_path, shell_->host()->inspect_json());
  }

  static std::string time_stamp() {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    return stamp;
  }

  // "Save image": the lab's view alone, at the framebuffer's full resolution, read before the
  // panel and overlays are drawn over the frame; into pictures_folder() (user_folders.h).
  void save_view(const LabHost& host, const DockLayout& layout) {
    std::string message;
    const std::string& lab = shell_->lab_name();
    try {
      const std::string path = new_picture_path(lab, ".png");
      // A file cglab names itself: a regular file or nothing (core/output_file.h, write_own_file).
      write_own_file(path, encode_png(host.read_view(layout)), InputFile::Links::refused);
      message = "image saved to " + path;
    } catch (const std::exception& e) {
      message = std::string("image not saved: ") + e.what();
    }
    shell_->say(message);
    std::fprintf(stderr, "cglab: %s\n", message.c_str());
  }

  // A new file in pictures_folder() (user_folders.h), made if need be: cglab-LAB-TIME[-N]EXTENSION.
  static std::string new_picture_path(const std::string& lab, const std::string& extension) {
    const std::filesystem::path folder = pictures_folder();
    std::filesystem::create_directories(folder);
    std::string path = (folder / ("cglab-" + lab + "-" + time_stamp() + extension)).string();
    for (int n = 2; std::filesystem::exists(path); ++n)
      path = (folder / ("cglab-" + lab + "-" + time_stamp() + "-" + std::to_string(n) + extension)).string();
    return path;
  }

  void say(const std::string& message) {
    shell_->say(message);
    std::fprintf(stderr, "cglab: %s\n", message.c_str());
  }

  // Ctrl+R: the view alone, each frame, into an MP4 (video/video_encoder.h, Debian's ffmpeg) —
  // started at the first frame after the key, at the view's size then, stopped by the key again,
  // by leaving the lab or the window, or by a change of the view's size.
  void record_view(const LabHost& host, const DockLayout& layout) {
    if (shell_->take_video_request()) {
      if (video_) {
        stop_video("");
        return;
      }
      try {
        video_.reset(new ViewVideo{VideoEncoder(VideoFormat::mp4, layout.view_width, layout.view_height, kVideoFps),
                                   shell_->lab_name(), frame_, layout.view_width, layout.view_height});
        say("recording the view (Ctrl+R stops)");
      } catch (const std::exception& e) {
        say(std::string("video not recorded: ") + e.what());
        return;
      }
    }
    if (!video_) return;
    if (layout.view_width != video_->width || layout.view_height != video_->height) {
      stop_video("recording stopped: the view changed size; ");
      return;
    }
    try {
      video_->encoder.add_frame(host.read_view(layout));
    } catch (const std::exception& e) {
      video_.reset();
      say(std::string("video not saved: ") + e.what());
    }
  }

  // Finishes the video and writes it, saying where; `why` starts the message ("" for the key).
  void stop_video(const std::string& why) {
    if (!video_) return;
    const std::unique_ptr<ViewVideo> video = std::move(video_);
    const int frames = video->encoder.frame_count();
    try {
      const std::string path = new_picture_path(video->lab, ".mp4");
      write_own_file(path, video->encoder.finish(), InputFile::Links::refused);
      char what[160];
      std::snprintf(what, sizeof what, ": %d frames at %d fps (frames %lld-%lld of the session)", frames, kVideoFps,
                    video->first_frame, video->first_frame + frames - 1);
      say(why + "video saved to " + path + what);
    } catch (const std::exception& e) {
      say(why + "video not saved: " + e.what());
    }
  }

  // The "recording" mark, in the view's bottom right corner (the readout holds the top left);
  // drawn after the view was read, so it is in the window and never in the video.
  void recording_mark(int framebuffer_width, int framebuffer_height) {
    const float scale = std::max(ImGui::GetIO().DisplayFramebufferScale.x, 1e-3f);
    const int view_width = dock_layout(framebuffer_width, 1, shell_->panel_shown(), shell_->panel_width()).view_width;
    const double seconds = video_->encoder.frame_count() / static_cast<double>(kVideoFps);
    char text[48];
    std::snprintf(text, sizeof text, "REC %d:%02d  Ctrl+R stops", static_cast<int>(seconds) / 60,
                  static_cast<int>(seconds) % 60);
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float right = view_width / scale - kOverlayMargin;
    const float top =
        framebuffer_height / std::max(ImGui::GetIO().DisplayFramebufferScale.y, 1e-3f) - kOverlayMargin - size.y - 8;
    const float radius = size.y * 0.4f, left = right - size.x - 3 * radius - 12;
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    draw->AddRectFilled(ImVec2(left, top), ImVec2(right, top + size.y + 8), IM_COL32(0, 0, 0, 170), 4);
    draw->AddCircleFilled(ImVec2(left + 4 + radius, top + 4 + size.y / 2), radius, IM_COL32(235, 30, 30, 255));
    draw->AddText(ImVec2(left + 8 + 2 * radius, top + 4), IM_COL32(255, 255, 255, 255), text);
  }

  void save_screenshot(const std::string& path) {
    const auto [width, height] = window_.framebuffer_size();
    std::string message;
    try {
      write_png(path, gl::read_pixels(width, height));
      message = "saved " + std::filesystem::absolute(path).string();  // wherever the window was started from
    } catch (const std::exception& e) {
      message = e.what();
    }
    shell_->say(message);
    std::fprintf(stderr, "cglab: %s\n", message.c_str());
  }

  ShellOptions options_;
  std::string settings_path_;
  WindowSettings settings_;
  gl::Window window_;
  std::optional<ReplayRecorder> recorder_;  // --record: every event written as it happens
  std::optional<LabShell> shell_;           // its labs torn down before the window's context goes
  long long frame_ = 0;
  // The video Ctrl+R records: its encoder, the lab and the session frame it began at, its size.
  struct ViewVideo {
    VideoEncoder encoder;
    std::string lab;
    long long first_frame;
    int width, height;
  };
  static constexpr int kVideoFps = 60;  // as `cglab shot --video` steps by default
  std::unique_ptr<ViewVideo> video_;
  bool panel_shown_ = true;
  int panel_width_ = kDefaultPanelWidth;
};

}  // namespace

int run_window_shell(const ShellOptions& options) {
  Shell shell(options);
  return shell.run();
}

std::vector<std::string> render_gallery(const std::string& directory, int width, int height) {
  std::filesystem::create_directories(directory);
  std::vector<std::string> written;
  gl::HeadlessContext surface(width, height);
  for (const LabInfo& info : labs()) {
    LabHost host(info, app_lab_context(), false);
    host.set_offline(true);
    host.controls().invoke_all(info.gallery_input);
    HeadlessRun run;
    run.width = width, run.height = height, run.frames = info.gallery_frames;
    run_headless_frames(run, host);
    const std::string path = directory + "/" + info.name + ".png";
    write_png(path, gl::read_pixels(width, height));
    written.push_back(path);
  }
  return written;
}

}  // namespace cglab
