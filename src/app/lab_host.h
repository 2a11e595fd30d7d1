// The one owner of an opened lab's frame (docs/architecture.md "The lab host"): LabHost makes the
// lab — its GL-free model and the view that draws it, through the registry (app/lab_registry.h) —
// in the GL context of its surface and tears the view down there, and does what happens in every
// frame the same way in the window, the page, `cglab shot`, the no-display gallery, the one-frame
// dumps and the benches — the replay's events due at the frame, the user's input in the order it
// came (keys and mouse, one queue), the lab's update, its draw into the view left of the docked
// panel, one ImGui frame of that panel, the recording and the read-back.
//
// Each call goes to the half of the lab it belongs to: controls, update, animating, status,
// offline work and the dump's state to the model; setup, teardown, drawing, the panel's own
// widgets, mouse events and what drawing read back (the dump's rest) to the view.
//
// What differs between those runs lies behind two small backends: the surface the frames are
// drawn on (a GLFW window, the EGL pbuffer, the page's WebGL canvas — gl/window.h,
// gl/headless_context.h) and the loop driver that asks for frames (the window's blocking loop in
// app/window_shell.cpp, run_headless_frames below for N headless frames, the browser's
// emscripten_set_main_loop in web/web_shell.cpp).
//
// Recording (the spec's record/replay; docs/controls-window.md): only what the user did is an
// event — a key's action, a panel click's change, a mouse gesture's change of the lab's own
// parameters — each once; what an action changes inside itself is part of it (core/controls.h).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/image.h"
#include "labs/panel.h"

namespace cglab {

// One input of the user, queued as it arrives and handled in that order once ImGui has seen the
// frame (app/mouse_routing.h): a key in gl/window.h's spelling, or a mouse event.
struct UserInput {
  bool is_key = false;
  std::string key;
  MouseEvent mouse;
};

class LabHost {
 public:
  // Makes the lab of `info` from `context` in the GL context that is current now, and sets its
  // view up.
  // `with_panel`: this run draws the docked panel, so replayed panel clicks reach it.
  LabHost(const LabInfo& info, const LabContext& context, bool with_panel);
  // The lab `name` of the registry (registered_lab's usage error when there is none), with `context`
  // (null: the app's, app_lab_context()).
  LabHost(const std::string& name, bool with_panel, const LabContext* context = nullptr);
  ~LabHost();  // the view's teardown: its GL context must still be current
  LabHost(const LabHost&) = delete;
  LabHost& operator=(const LabHost&) = delete;

  const LabInfo& info() const { return info_; }
  // The lab's model, for what a caller reads of its own lab (a bench's statistics).
  LabModel& model() { return *model_; }

  // Everything the user can change or do (the model's declaration, core/controls.h).
  Controls& controls() { return model_->controls(); }
  // True while the model wants continuous frames (simulation running, progressive render).
  bool animating() const { return model_->animating(); }
  // The model's line for the status bar.
  std::string status() const { return model_->status(); }
  // Headless pictures (`cglab shot`, the gallery, the dumps) call this before the first frame: the
  // model then does completely and the same way every time what a window spreads over frames by
  // the wall clock (the ray tracer's progressive passes).
  void set_offline(bool offline) { model_->set_offline(offline); }

  // The replay to play from the next begin(): validated events of `path` (lab_session.h). When it
  // carries the panel's own changes (events marked from_panel), those are applied as recorded and
  // the recorded clicks that made them only move the panel's pointer: a click lands wherever the
  // panel's layout puts it at this size, a recorded value is exact.
  void play(std::vector<ReplayEvent> events, std::string path);
  bool replay_pending() const { return next_ < replay_.size(); }

  // From now on every event the user makes is written to `recorder` at frame *clock (null: the
  // frame begin() was last given). A change the panel makes while it is drawn in frame N is
  // written at frame N+1: it acts from the next frame's update on, which is where a replay applies
  // it.
  void record_to(ReplayRecorder* recorder, const long long* clock);

  // Frame `frame` begins: applies the replay's events due by it, in order; panel mouse events go
  // to `pointer` (with no panel, they are dropped).
  void begin(long long frame, PanelPointer* pointer);
  // A key of the lab's key table runs its action; any other key does nothing. Throws what the
  // action throws.
  void key(const std::string& key);
  // A mouse event of the window at framebuffer pixel (x, y up): to the lab's view when it lies
  // over the view (app/mouse_routing.h), where what the gesture changes in the lab's parameters is
  // recorded as `set` events; over the panel, the left button's presses, releases and drags are
  // recorded at panel coordinates (ImGui's: y down, points).
  void mouse(const MouseEvent& event, bool imgui_wants_mouse, int view_width, int framebuffer_height,
             float points_per_pixel_x, float points_per_pixel_y);
  // The model's update(dt) (none when dt < 0), then the view's draw into the view of `layout`.
  void step(double dt, const DockLayout& layout);
  // draw_docked_panel of the model's controls and the view's widgets; the changes it makes are the
  // panel's.
  int panel(int width, int height, int panel_width, std::string* message, PanelMenu* menu = nullptr);
  // The view as drawn (the framebuffer's bottom-left layout.view_width × view_height pixels).
  Image read_view(const DockLayout& layout) const;
  // The lab's state as the dumps print it: one JSON object of the model's members, then the view's
  // (what it read back from GL), and a newline.
  std::string inspect_json() const;

 private:
  void record(const std::string& event, bool from_panel);
  LabHost(const LabInfo& info, ModelAndView lab, bool with_panel);
  const LabInfo& info_;
  std::unique_ptr<LabModel> model_;
  std::unique_ptr<LabView> view_;  // after model_: destroyed first, as it refers to the model
  std::vector<ReplayEvent> replay_;
  std::string replay_path_;
  bool with_panel_;
  bool replay_has_panel_changes_ = false;
  std::size_t next_ = 0;
  ReplayRecorder* recorder_ = nullptr;
  const long long* clock_ = nullptr;
  long long frame_ = 0;
  bool in_panel_ = false;
  bool left_down_over_panel_ = false;
  // While a mouse gesture runs in the view: the parameters' values as last recorded.
  std::vector<std::string> gesture_baseline_;
  bool in_gesture_ = false;
};

struct HeadlessRun {
  int width = 1280, height = 720;
  long long frames = 1;                     // frames 0 … frames-1
  bool update = true;                       // false: draw without an animation step (the one-frame dumps)
  double step_seconds = 1.0 / 60.0;         // the lab time each frame advances (`shot --fps`)
  bool panel = false;                       // draw the docked panel each frame (`shot --panel`)
  std::vector<PanelItem>* items = nullptr;  // where the last frame's panel drew its buttons (labs/panel.h)
  // Called before each frame's step with the frame's number: a headless session's input, given to
  // the host (LabHost::key, LabHost::mouse) and, for the panel, to the frame's panel pointer.
  std::function<void(long long frame, const DockLayout& layout, PanelPointer& pointer)> before_step;
  // Called after each frame's draw, before its panel: the view alone is in the framebuffer (what
  // the window's Ctrl+S reads).
  std::function<void(long long frame, const DockLayout& layout)> after_step;
  // Called when the frame is complete, its panel included: the picture `shot -o` would write (one
  // frame of `shot --video`).
  std::function<void(long long frame)> after_frame;
};
// The loop driver of N headless frames, in the current (headless) surface; the last frame is left
// in the framebuffer.
void run_headless_frames(const HeadlessRun& run, LabHost& host);

// The labs a shell (the window, the page) has opened in this run, each with its host: kept alive
// when the student goes back to the launcher, so its triangles, poses and settings are there again
// when it is reopened. Set up in the shell's GL context; torn down with it.
class OpenedLabs {
 public:
  OpenedLabs() = default;
  OpenedLabs(const OpenedLabs&) = delete;
  OpenedLabs& operator=(const OpenedLabs&) = delete;
  // The host of lab `name`: made (with a panel, from `context`, null: the app's) the first time it
  // is asked for, when `first_time` is also called (to give it a replay, to record it, to observe
  // its controls).
  LabHost& open(const std::string& name, const std::function<void(LabHost&)>& first_time = {},
                const LabContext* context = nullptr);

 private:
  std::map<std::string, std::unique_ptr<LabHost>> opened_;
};

// The one-frame dumps (`rotations dump`, `flight dump`): in a headless surface of the given size,
// makes the lab, applies --set, --input and every --replay event in order (a dump is one frame,
// and no animation step runs, so the state is exactly what the inputs made), draws one frame, and
// returns LabHost::inspect_json, read while the surface is still current.
std::string render_single_frame(const ArgParser& parser, const std::string& lab_name, int width, int height);

// `cglab LAB dump [--json] [--size WxH]` with the lab options (docs/rotations-and-flight.md): parses `args`
// with `parser`, renders one frame of the lab as render_single_frame does and prints its JSON on
// stdout (a failed write is an error).
int run_lab_dump(ArgParser& parser, std::span<const std::string> args, const std::string& lab_name);

}  // namespace cglab
