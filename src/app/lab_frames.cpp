// See lab_frames.h.
#include "app/lab_frames.h"

#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include "core/json.h"
#include "core/standard_output.h"
#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab {

LabFrames::LabFrames(Lab& lab, std::vector<ReplayEvent> replay, std::string replay_path, bool with_panel)
    : lab_(lab), replay_(std::move(replay)), replay_path_(std::move(replay_path)), with_panel_(with_panel) {}

void LabFrames::record_to(ReplayRecorder* recorder, const long long* clock) {
  recorder_ = recorder, clock_ = clock;
  lab_.controls().set_observer([this](const std::string& event) { record(event); });
}

void LabFrames::record(const std::string& event) {
  if (!recorder_) return;
  ReplayEvent e{clock_ ? *clock_ : frame_, event, 0, in_panel_};
  recorder_->record(e);
}

void LabFrames::record_panel_mouse(const PanelMouse& mouse) {
  const bool was = std::exchange(in_panel_, false);
  record(format_panel_mouse(mouse));
  in_panel_ = was;
}

void LabFrames::begin(long long frame, PanelPointer* pointer) {
  frame_ = frame;
  for (; next_ < replay_.size() && replay_[next_].frame <= frame; ++next_) {
    const ReplayEvent& e = replay_[next_];
    if (is_panel_mouse(e)) {
      if (with_panel_ && pointer) pointer->push(parse_panel_mouse(e.event));
    } else if (!(with_panel_ && e.from_panel)) {
      apply_replay_event(replay_path_, lab_.controls(), e);
    }
  }
}

void LabFrames::step(double dt, const DockLayout& layout) {
  if (dt >= 0) lab_.update(dt);
  glViewport(0, 0, layout.view_width, layout.view_height);
  lab_.draw(layout.view_width, layout.view_height);
}

int LabFrames::panel(const std::string& title, int width, int height, int panel_width, std::string* message,
                     PanelMenu* menu) {
  in_panel_ = true;
  const int resized = draw_docked_panel(lab_, title, width, height, panel_width, message, menu);
  in_panel_ = false;
  return resized;
}

void run_headless_frames(const HeadlessRun& run, LabFrames& frames) {
  const DockLayout layout = dock_layout(run.width, run.height, run.panel);
  PanelPointer pointer;
#ifndef __EMSCRIPTEN__  // the page's panel is its own ImGui; its shots have none (docked_panel.h)
  std::optional<HeadlessImGui> imgui;
  if (run.panel) imgui.emplace();
#endif
  set_panel_item_log(run.items);
  std::string message;
  for (long long frame = 0; frame < run.frames; ++frame) {
    frames.begin(frame, &pointer);
    frames.step(run.update ? 1.0 / 60.0 : -1.0, layout);
#ifndef __EMSCRIPTEN__
    if (!imgui) continue;
    imgui->render(
        run.width, run.height,
        [&] {
          if (run.items) run.items->clear();  // the frame drawn last is the one listed
          frames.panel(run.title, run.width, run.height, layout.panel_width, &message);
        },
        &pointer);
#endif
  }
  set_panel_item_log(nullptr);
  glFinish();
  if (!message.empty()) std::fprintf(stderr, "cglab: panel: %s\n", message.c_str());
}

OpenedLabs::~OpenedLabs() {
  for (auto& [name, opened] : opened_) opened.lab->teardown();
}

OpenedLabs::Opened& OpenedLabs::open(const std::string& name, std::vector<ReplayEvent> replay,
                                     const std::string& replay_path, const std::function<void(Opened&)>& first_time,
                                     const LabContext* context) {
  auto found = opened_.find(name);
  if (found != opened_.end()) return found->second;
  Opened opened{create_lab(name, context ? *context : app_lab_context()), nullptr};
  opened.lab->setup();
  opened.frames = std::make_unique<LabFrames>(*opened.lab, std::move(replay), replay_path, true);
  Opened& stored = opened_.emplace(name, std::move(opened)).first->second;
  if (first_time) first_time(stored);
  return stored;
}

void render_single_frame(const ArgParser& parser, Lab& lab, int width, int height,
                         const std::function<void()>& inspect) {
  gl::HeadlessContext context(width, height);
  lab.setup();
  LabFrames frames(lab, apply_lab_options(parser, lab, -1), parser.get("--replay"), false);
  frames.begin(std::numeric_limits<long long>::max(), nullptr);
  HeadlessRun run;
  run.width = width, run.height = height, run.update = false;
  run_headless_frames(run, frames);
  inspect();
  lab.teardown();
}

int run_lab_dump(ArgParser& parser, std::span<const std::string> args, const std::string& lab_name) {
  parser.positional("SUBCOMMAND", "dump")
      .flag("--json", "print JSON (the only format; accepted for the contract's spelling)")
      .option("--size", "WxH", "offscreen framebuffer size (default 640x480)");
  add_lab_options(parser);
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("SUBCOMMAND") != "dump")
    parser.fail("unknown " + lab_name + " subcommand '" + *parser.positional_value("SUBCOMMAND") + "' (expected dump)");
  const auto [width, height] = parser.get_size("--size", {640, 480}, 2, 8192);
  const auto lab = create_lab(lab_name);
  if (print_lab_lists(parser, *lab)) return 0;
  JsonWriter json;
  // The lab writes its state: its model's part, then what its view read back from GL.
  render_single_frame(parser, *lab, width, height, [&] {
    json.begin_object();
    lab->inspect(json);
    json.end_object();
  });
  write_standard_output(json.str() + "\n");
  return 0;
}

}  // namespace cglab
