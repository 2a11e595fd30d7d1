// The one frame loop of a lab: what happens in each frame is
// the same in the window, in `cglab shot`, in the no-display gallery and in the one-frame dumps —
// the replay's events due at the frame, the lab's update, its draw into the view left of the
// docked panel, and (with a panel) one ImGui frame of that panel, into which replayed mouse events
// at panel coordinates are fed, so a recorded click on a panel button acts headlessly too.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/docked_panel.h"
#include "app/lab_session.h"
#include "labs/panel.h"

namespace cglab {

class LabFrames {
 public:
  // `with_panel`: this run draws the docked panel, so replayed panel clicks act and the changes
  // they made when recorded (from_panel) are skipped; without a panel it is the other way round.
  LabFrames(Lab& lab, std::vector<ReplayEvent> replay, std::string replay_path, bool with_panel);
  // From now on every change to the lab's controls is written to `recorder` at frame *clock,
  // (null: the frame begin() was last given), marked from_panel while the panel is being drawn.
  void record_to(ReplayRecorder* recorder, const long long* clock);
  void record_panel_mouse(const PanelMouse& mouse);
  // Frame `frame` begins: applies the replay's events due by it, in order; panel mouse events go
  // to `pointer` (none with no panel).
  void begin(long long frame, PanelPointer* pointer);
  bool replay_pending() const { return next_ < replay_.size(); }
  // The lab's update(dt) (none when dt < 0), then its draw into the view of `layout`.
  void step(double dt, const DockLayout& layout);
  // draw_docked_panel; the changes it makes are the panel's.
  int panel(const std::string& title, int width, int height, int panel_width, std::string* message,
            PanelMenu* menu = nullptr);

 private:
  void record(const std::string& event);
  Lab& lab_;
  std::vector<ReplayEvent> replay_;
  std::string replay_path_;
  bool with_panel_;
  std::size_t next_ = 0;
  ReplayRecorder* recorder_ = nullptr;
  const long long* clock_ = nullptr;
  long long frame_ = 0;
  bool in_panel_ = false;
};

struct HeadlessRun {
  int width = 1280, height = 720;
  long long frames = 1;                     // frames 0 … frames-1
  bool update = true;                       // false: draw without an animation step (the one-frame dumps)
  bool panel = false;                       // draw the docked panel each frame (`shot --panel`)
  std::string title;                        // the panel's title
  std::vector<PanelItem>* items = nullptr;  // where the last frame's panel drew its buttons (labs/panel.h)
};
// Runs the frames in the current (headless) context; the last frame is left in the framebuffer.
void run_headless_frames(const HeadlessRun& run, LabFrames& frames);

// The labs a shell (the window, the page) has opened in this run, each with its frame loop: kept
// alive when the student goes back to the launcher, so its triangles, poses and settings are there
// again when it is reopened. Set up in the shell's GL context; torn down with it.
class OpenedLabs {
 public:
  struct Opened {
    std::unique_ptr<Lab> lab;
    std::unique_ptr<LabFrames> frames;
  };
  OpenedLabs() = default;
  OpenedLabs(const OpenedLabs&) = delete;
  OpenedLabs& operator=(const OpenedLabs&) = delete;
  ~OpenedLabs();
  // The lab `name`: made, set up and given `replay` (a frame loop with a panel) the first time it is
  // asked for, when `first_time` is also called (to record it, to observe its controls).
  // `context`: what the lab is made with (null: app_lab_context()).
  Opened& open(const std::string& name, std::vector<ReplayEvent> replay = {}, const std::string& replay_path = {},
               const std::function<void(Opened&)>& first_time = {}, const LabContext* context = nullptr);

 private:
  std::map<std::string, Opened> opened_;
};

// The one-frame dumps (`rotations dump`, `flight dump`): in a headless context of the given size,
// sets the lab up, applies --set, --input and every --replay event in order (a dump is one frame,
// and no animation step runs, so the state is exactly what the inputs made), draws one frame, and
// calls `inspect` while the context is still current, before teardown.
void render_single_frame(const ArgParser& parser, Lab& lab, int width, int height,
                         const std::function<void()>& inspect);

// `cglab LAB dump [--json] [--size WxH]` with the lab options (docs/reference.md, "Rotations" and
// "Flight"): parses `args` with `parser`, renders one frame of the lab as render_single_frame does
// and prints the lab's Lab::inspect as one JSON object on stdout (a failed write is an error).
int run_lab_dump(ArgParser& parser, std::span<const std::string> args, const std::string& lab_name);

}  // namespace cglab
