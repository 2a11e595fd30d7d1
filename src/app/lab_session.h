// Driving a lab the same way in a window and headlessly: applying --set/--input/--replay, the
// recorder, and the lab options every command that opens a lab shares (the frame loop is
// app/lab_host.h). A replay is data, not a script: every
// event is checked against the lab's controls before the first frame, and actions that write files
// run from a replay only with --allow-writes (docs/reference.md, "Labs in a window and headless").
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/lab_registry.h"
#include "core/output_file.h"

namespace cglab {

// One recorded or replayed event: at frame `frame`, "set KEY=VALUE", "action NAME[:ARG]", or a
// mouse event over the docked panel, "panel press|release|move X,Y" (ImGui's coordinates: pixels
// from the window's top-left corner). A set or action the panel made is written with a trailing
// " panel" (`from_panel`): a run with a panel replays the click that made it and skips it, a run
// without one (a dump, a plain shot) applies it and skips the clicks — one recording, both ways.
struct ReplayEvent {
  long long frame = 0;
  std::string event;
  int line = 0;  // in the replay file; 0 for a recorded event
  bool from_panel = false;
};

// A mouse event at panel coordinates, parsed from a ReplayEvent's "panel KIND X,Y".
struct PanelMouse {
  enum class Type { Move, Press, Release };
  Type type = Type::Move;
  float x = 0, y = 0;
};
bool is_panel_mouse(const ReplayEvent& event);
// Throws cglab::Error on a malformed one.
PanelMouse parse_panel_mouse(std::string_view event);
std::string format_panel_mouse(const PanelMouse& mouse);

// The last line of a recording, "FRAME end": the session's last frame (a replay without --frames
// runs through it). A recording cut short (the process killed) has none; its last event is its end.
bool is_replay_end(const ReplayEvent& event);
// The last frame a replay reaches: its end, else its last event's frame (0 for none).
long long replay_last_frame(const std::vector<ReplayEvent>& events);

// Reads a replay file (lines "FRAME set KEY=VALUE [panel]" / "FRAME action NAME [panel]" /
// "FRAME panel KIND X,Y", and a last "FRAME end"); FILE:LINE errors.
std::vector<ReplayEvent> read_replay(const std::string& path);
void write_replay(const std::string& path, const std::vector<ReplayEvent>& events);
// `--record FILE`: writes each event as it happens, one write(2) a line through the output
// writer (core/output_file.h, AppendingOutput: the file is this run's alone while it records), so
// a session that is killed keeps everything up to its last event (docs/controls-window.md).
class ReplayRecorder {
 public:
  explicit ReplayRecorder(
      const std::string& path);           // checks, truncates, writes the header; throws cglab::Error naming the path
  void record(const ReplayEvent& event);  // throws cglab::Error when the write fails
  // The session is over after drawing frame `last_frame`: writes the end line (at the later of
  // that frame and the last event's) and makes the file durable.
  void finish(long long last_frame);

 private:
  AppendingOutput file_;
  long long last_event_frame_ = 0;
};
// Applies one event to a lab's controls (throws cglab::Error on a bad one).
void apply_event(Controls& controls, const std::string& event);

struct ReplayRules {
  bool allow_writes = false;  // --allow-writes: actions declared writes_file() may run
  long long frames = -1;      // frames the run draws (0 … frames-1); -1 when it has no last frame
};
// Checks every event of a replay file without applying any: the parameter or action exists, the
// value is valid, the action's argument is given as declared, a file-writing action is allowed
// (and its folder writable), a file-reading action names a regular file, and the frame is drawn.
// The first failure is an InputError at the event's line of `path`.
void validate_replay(const std::string& path, const std::vector<ReplayEvent>& events, const Controls& controls,
                     const ReplayRules& rules);
// apply_event for a replayed event: a failure is an InputError at the event's line of `path`.
void apply_replay_event(const std::string& path, Controls& controls, const ReplayEvent& event);

// The named lab's registry entry, or a usage error listing the built labs. Its view needs a
// current GL context (LabHost makes the lab in its surface's); the model alone needs none.
const LabInfo& registered_lab(const std::string& name);
std::unique_ptr<LabModel> create_lab_model(const std::string& name);
std::unique_ptr<LabModel> create_lab_model(const std::string& name, LabContext context);
// What the app hands every lab it creates (labs/lab_context.h): the process's data paths (as set
// after --scenes), its profiler and the steady clock.
LabContext app_lab_context();
// --student LIB.so (gui and shot): the lab runs with a student's library (docs/exercises.md).
void add_student_option(ArgParser& parser);
// app_lab_context() with --student's library (checked to be a file, and `lab` to run one).
LabContext app_lab_context(const ArgParser& parser, const std::string& lab);
// --student's two checks, which the launcher's library chooser (app/student_choice.h) makes too:
// why `lab` runs no student's code ("the homework lab does not run students' code yet; grade it
// with …"), why `library` cannot be loaded ("LIB: no such file"); nullopt when it can.
std::optional<std::string> student_lab_problem(const std::string& lab);
std::optional<std::string> student_file_problem(const std::string& library);
// `context` running `library` (checked) in the child process of cglab-exercise-runner.
LabContext with_student_library(LabContext context, const std::string& library);

// The lab-driving options every lab command shares: --set, --input, --replay, --allow-writes,
// --scenes.
void add_lab_options(ArgParser& parser);
// --scenes DIR (repeatable): scene folders searched before the shipped ones (core/data_paths.h).
// Call right after parsing, before the lab is created; a DIR that is not a folder is an error.
void add_scene_option(ArgParser& parser);
void apply_scene_option(const ArgParser& parser);
// Reads and validates --replay for a lab's `controls` (nothing when it is absent); `frames` as in
// ReplayRules.
std::vector<ReplayEvent> read_validated_replay(const ArgParser& parser, const Controls& controls, long long frames);
// `--record FILE` may name no other file of the run (docs/hardening.md): not `others` (its
// outputs), not --replay, not a file an --input or replayed action names. A usage error (exit 2).
void check_record_path(const ArgParser& parser, const std::vector<std::string>& others,
                       const std::vector<ReplayEvent>& replay);
// Applies --set (all), then --input (in order); a bad one is a usage error.
void apply_set_and_input(const ArgParser& parser, Controls& controls);
// Validates --replay, then applies --set (all), then --input (in order). Replay events are
// returned for frame-wise use (apply_replay_event with parser.get("--replay")).
std::vector<ReplayEvent> apply_lab_options(const ArgParser& parser, Controls& controls, long long frames);

// Handles --list-actions, --list-parameters and --describe-markdown: prints and returns true if
// any was given (the command then exits 0).
bool print_lab_lists(const ArgParser& parser, const Controls& controls);

}  // namespace cglab
