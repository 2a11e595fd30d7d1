// See lab_host.h.
#include "app/lab_host.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include "app/lab_registry.h"
#include "app/mouse_routing.h"
#include "core/error.h"
#include "core/json.h"
#include "core/progress.h"
#include "core/standard_output.h"
#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab {

LabHost::LabHost(const LabInfo& info, const LabContext& context, bool with_panel)
    : LabHost(info, info.create(context), with_panel) {}

LabHost::LabHost(const std::string& name, bool with_panel, const LabContext* context)
    : LabHost(registered_lab(name), context ? *context : app_lab_context(), with_panel) {}

LabHost::LabHost(const LabInfo& info, ModelAndView lab, bool with_panel)
    : info_(info), model_(std::move(lab.model)), view_(std::move(lab.view)), with_panel_(with_panel) {
  view_->setup();
}

LabHost::~LabHost() { view_->teardown(); }

void LabHost::play(std::vector<ReplayEvent> events, std::string path) {
  replay_ = std::move(events);
  replay_path_ = std::move(path);
  next_ = 0;
  replay_has_panel_changes_ =
      std::any_of(replay_.begin(), replay_.end(), [](const ReplayEvent& e) { return e.from_panel; });
}

void LabHost::record_to(ReplayRecorder* recorder, const long long* clock) {
  recorder_ = recorder, clock_ = clock;
  model_->controls().set_observer([this](const std::string& event) { record(event, in_panel_); });
}

void LabHost::record(const std::string& event, bool from_panel) {
  if (!recorder_) return;
  const long long frame = (clock_ ? *clock_ : frame_) + (from_panel ? 1 : 0);
  recorder_->record(ReplayEvent{frame, event, 0, from_panel});
  // A gesture's own changes are compared with what was last written, not written twice.
  if (in_gesture_) gesture_baseline_ = model_->controls().values();
}

void LabHost::begin(long long frame, PanelPointer* pointer) {
  frame_ = frame;
  for (; next_ < replay_.size() && replay_[next_].frame <= frame; ++next_) {
    const ReplayEvent& e = replay_[next_];
    if (is_replay_end(e)) continue;  // the frame the run reaches, not an event
    if (is_panel_mouse(e)) {
      if (with_panel_ && pointer) pointer->push(parse_panel_mouse(e.event));
    } else if (replay_has_panel_changes_ || !(with_panel_ && e.from_panel)) {
      apply_replay_event(replay_path_, model_->controls(), e);
    }
  }
}

void LabHost::key(const std::string& key) {
  if (const Action* a = model_->controls().find_action_by_key(key)) model_->controls().invoke(a->name);
}

void LabHost::mouse(const MouseEvent& e, bool imgui_wants_mouse, int view_width, int framebuffer_height,
                    float points_per_pixel_x, float points_per_pixel_y) {
  const bool over_view = mouse_over_view(e, imgui_wants_mouse, view_width);
  if (mouse_reaches_view(e, imgui_wants_mouse, view_width)) {
    // What the gesture changed in the lab's parameters (a drag's camera angles, the wheel's
    // distance, a dragged obstacle, a picked particle), beyond the events the lab itself sent
    // through its controls meanwhile: recorded as the lab's own `set` events.
    Controls& controls = model_->controls();
    in_gesture_ = recorder_ != nullptr;
    if (in_gesture_) gesture_baseline_ = controls.values();
    try {
      view_->mouse(e);
    } catch (...) {
      in_gesture_ = false;
      throw;
    }
    if (in_gesture_) {
      const std::vector<std::string> now = controls.values();
      in_gesture_ = false;
      for (std::size_t i = 0; i < now.size() && i < gesture_baseline_.size(); ++i)
        if (now[i] != gesture_baseline_[i]) record("set " + controls.parameters()[i].key + "=" + now[i], false);
    }
  }
  // Over the panel, the left button's presses, releases and drags, so that a replay with a panel
  // moves its pointer the same way.
  if (over_view || e.button != 0 || e.type == MouseEvent::Type::Scroll) return;
  if (e.type == MouseEvent::Type::Move && !left_down_over_panel_) return;
  if (e.type == MouseEvent::Type::Press) left_down_over_panel_ = true;
  if (e.type == MouseEvent::Type::Release) left_down_over_panel_ = false;
  PanelMouse m;
  m.type = e.type == MouseEvent::Type::Press     ? PanelMouse::Type::Press
           : e.type == MouseEvent::Type::Release ? PanelMouse::Type::Release
                                                 : PanelMouse::Type::Move;
  m.x = static_cast<float>(e.x) * points_per_pixel_x;
  m.y = static_cast<float>(framebuffer_height - e.y) * points_per_pixel_y;
  record(format_panel_mouse(m), false);
}

void LabHost::step(double dt, const DockLayout& layout) {
  if (dt >= 0) model_->update(dt);
  glViewport(0, 0, layout.view_width, layout.view_height);
  view_->draw(layout.view_width, layout.view_height);
}

int LabHost::panel(int width, int height, int panel_width, std::string* message, PanelMenu* menu) {
  // Replaying a recording that holds the panel's changes: the replayed clicks move the pointer
  // and nothing else (their changes come from the recording, exactly as made).
  Controls& controls = model_->controls();
  const bool mute = replay_has_panel_changes_ && replay_pending();
  std::vector<std::string> before;
  if (mute) before = controls.values(), controls.set_muted(true);
  in_panel_ = true;
  int resized = panel_width;
  try {
    resized = draw_docked_panel(*model_, *view_, info_.title, width, height, panel_width, message, menu);
  } catch (...) {
    in_panel_ = false;
    if (mute) controls.set_muted(false), controls.restore_values(before);
    throw;
  }
  in_panel_ = false;
  if (mute) controls.set_muted(false), controls.restore_values(before);
  return resized;
}

Image LabHost::read_view(const DockLayout& layout) const {
  glFinish();
  return gl::read_pixels(layout.view_width, layout.view_height);
}

std::string LabHost::inspect_json() const {
  JsonWriter json;
  json.begin_object();
  model_->inspect(json);
  view_->inspect(json);
  json.end_object();
  return json.str() + "\n";
}

void run_headless_frames(const HeadlessRun& run, LabHost& host) {
  const DockLayout layout = dock_layout(run.width, run.height, run.panel);
  PanelPointer pointer;
#ifndef __EMSCRIPTEN__  // the page's panel is its own ImGui; its shots have none (docked_panel.h)
  std::optional<HeadlessImGui> imgui;
  if (run.panel) imgui.emplace();
#endif
  set_panel_item_log(run.items);
  std::string message;
  Progress progress("rendering", "frames", static_cast<std::uint64_t>(run.frames));  // only past 2 s
  for (long long frame = 0; frame < run.frames; ++frame) {
    progress.update(static_cast<std::uint64_t>(frame));
    host.begin(frame, &pointer);
    if (run.before_step) run.before_step(frame, layout, pointer);
    host.step(run.update ? run.step_seconds : -1.0, layout);
    if (run.after_step) run.after_step(frame, layout);
#ifndef __EMSCRIPTEN__
    if (imgui)
      imgui->render(
          run.width, run.height,
          [&] {
            if (run.items) run.items->clear();  // the frame drawn last is the one listed
            host.panel(run.width, run.height, layout.panel_width, &message);
          },
          &pointer);
#endif
    if (run.after_frame) run.after_frame(frame);
  }
  set_panel_item_log(nullptr);
  glFinish();
  // A change the panel could not make (a replayed click that chose a scene that does not load) is
  // a state the run did not reach: the run fails, and writes nothing (docs/reference.md).
  if (!message.empty()) throw Error(message);
}

LabHost& OpenedLabs::open(const std::string& name, const std::function<void(LabHost&)>& first_time,
                          const LabContext* context) {
  // A lab with a student's library is another lab than without (or with another library).
  const std::string key = context && !context->student_library.empty() ? name + "\n" + context->student_library : name;
  auto found = opened_.find(key);
  if (found != opened_.end()) return *found->second;
  LabHost& host = *opened_.emplace(key, std::make_unique<LabHost>(name, true, context)).first->second;
  if (first_time) first_time(host);
  return host;
}

std::string render_single_frame(const ArgParser& parser, const std::string& lab_name, int width, int height) {
  gl::HeadlessContext surface(width, height);
  LabHost host(lab_name, false);
  host.play(apply_lab_options(parser, host.controls(), -1), parser.get("--replay"));
  host.begin(std::numeric_limits<long long>::max(), nullptr);
  HeadlessRun run;
  run.width = width, run.height = height, run.update = false;
  run_headless_frames(run, host);
  return host.inspect_json();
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
  if (print_lab_lists(parser, create_lab_model(lab_name)->controls())) return 0;
  write_standard_output(render_single_frame(parser, lab_name, width, height));
  return 0;
}

}  // namespace cglab
