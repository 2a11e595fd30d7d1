// Driving a lab the same way in a window and headlessly: applying --set/--input/--replay, the
// recorder, and the fixed-step frame loop that `shot` uses.
#pragma once

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/args.h"
#include "labs/lab.h"

namespace cglab {

// One recorded or replayed event: at frame `frame`, either "set KEY=VALUE" or "action NAME[:ARG]".
struct ReplayEvent {
  long long frame = 0;
  std::string event;
};

// Reads a replay file (lines "FRAME set KEY=VALUE" / "FRAME action NAME"); FILE:LINE errors.
std::vector<ReplayEvent> read_replay(const std::string& path);
void write_replay(const std::string& path, const std::vector<ReplayEvent>& events);

// `--record FILE`: writes each event as it happens, one flushed line each, so a session that is
// killed keeps everything up to its last event (CONTRACTS "Window and headless panels").
class ReplayRecorder {
 public:
  explicit ReplayRecorder(const std::string& path);  // truncates; throws cglab::Error naming the path
  ~ReplayRecorder();
  ReplayRecorder(const ReplayRecorder&) = delete;
  ReplayRecorder& operator=(const ReplayRecorder&) = delete;
  void record(const ReplayEvent& event);  // throws cglab::Error when the write fails

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};
// Applies one event to a lab's controls (throws cglab::Error on a bad one).
void apply_event(Controls& controls, const std::string& event);

// Creates the named lab or fails with a usage error listing the built labs.
std::unique_ptr<Lab> create_lab(const std::string& name);

// The lab-driving options every lab command shares: --set, --input, --replay, --scenes.
void add_lab_options(ArgParser& parser);
// --scenes DIR (repeatable): scene folders searched before the shipped ones (core/data_paths.h).
// Call right after parsing, before the lab is created; a DIR that is not a folder is an error.
void add_scene_option(ArgParser& parser);
void apply_scene_option(const ArgParser& parser);
// Applies --set (all), then --input (in order). Replay events are returned for frame-wise use.
std::vector<ReplayEvent> apply_lab_options(const ArgParser& parser, Lab& lab);

// Handles --list-actions, --list-parameters and --describe-markdown: prints and returns true if
// any was given (the command then exits 0).
bool print_lab_lists(const ArgParser& parser, Lab& lab);

// The one-frame dumps (`rotations dump`, `flight dump`): in a headless context of the given size,
// sets the lab up, applies --set, --input and every --replay event in order (a dump is one frame,
// and no animation step runs, so the state is exactly what the inputs made), draws one frame, and
// calls `inspect` while the context is still current, before teardown.
void render_single_frame(const ArgParser& parser, Lab& lab, int width, int height, const std::function<void()>& inspect);

}  // namespace cglab
