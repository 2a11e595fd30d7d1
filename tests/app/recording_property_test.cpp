// The property that makes a recording worth having (docs/controls-window.md "Recording and
// replaying"): for every lab of the registry, a seeded random session — keys of the lab's key
// table, clicks on its docked panel, and mouse gestures in its view (left drags, shift-drags, right
// clicks, the wheel) — driven through the headless lab host exactly as the window drives it, and
// recorded with the recorder the window uses, replays with `cglab shot --replay` to the same final
// state (the lab's inspect JSON) and the same pixels. And a round trip per declared action and
// parameter: each once, recorded, replayed, the same state and picture.
//
// Independent of the code under test: the live state is what the lab itself reports after the
// session, the replay is another process reading the recording file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/controls.h"
#include "core/image.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

constexpr int kWidth = 640, kHeight = 400;

// What a run of a lab starts from, both live and replayed (--set): the particles few, so that
// hundreds of frames stay quick.
std::vector<std::string> starting_sets(const std::string& lab) {
  if (lab == "particles") return {"count=1500", "warmup=0"};
  return {};
}

// The keys a random session types: every key of the lab's table whose action neither writes a
// file (a replay may not, without --allow-writes) nor opens a file chooser (a modal dialog).
std::vector<std::string> session_keys(const Controls& controls) {
  std::vector<std::string> keys;
  for (const Action& a : controls.actions())
    if (!a.key.empty() && !a.file_output && !a.file_input && a.opens_chooser_of.empty()) keys.push_back(a.key);
  return keys;
}

struct Outcome {
  std::string json;
  Image image;  // the whole framebuffer
  Image view;   // the view alone, before the panel was drawn over the frame (live sessions)
  long long frames = 0;
};

// One input of a scripted session, at its frame.
using Script = std::function<void(long long frame, const DockLayout& layout, PanelPointer& pointer, LabHost& host)>;

// Runs `frames` frames of `lab` with a panel in a headless surface, `script` giving each frame's
// input, recorded to `recording`.
Outcome run_live(const std::string& lab, long long frames, const std::string& recording, const Script& script) {
  gl::HeadlessContext surface(kWidth, kHeight);
  LabHost host(lab, true);
  host.set_offline(true);
  for (const auto& s : starting_sets(lab)) host.controls().set(s);
  ReplayRecorder recorder(recording);
  host.record_to(&recorder, nullptr);
  HeadlessRun run;
  run.width = kWidth, run.height = kHeight, run.frames = frames, run.panel = true;
  run.before_step = [&](long long frame, const DockLayout& layout, PanelPointer& pointer) {
    script(frame, layout, pointer, host);
  };
  Outcome live;
  run.after_step = [&](long long frame, const DockLayout& layout) {
    if (frame == frames - 1) live.view = host.read_view(layout);
  };
  run_headless_frames(run, host);
  live.image = gl::read_pixels(kWidth, kHeight);
  live.json = host.inspect_json();
  live.frames = frames;
  recorder.finish(frames - 1);
  return live;
}

// The recording replayed by `cglab shot --replay` (no --frames: through its end), with or without
// the panel.
Outcome replayed(const std::string& lab, const std::string& recording, bool panel,
                 const testing::ScratchFolder& folder) {
  // Without the panel, at the size of the view beside it.
  const int width = panel ? kWidth : dock_layout(kWidth, kHeight, true).view_width;
  std::string sets;
  for (const auto& s : starting_sets(lab)) sets += " --set " + s;
  const std::string png = folder.at(lab + "-replayed.png"), json = folder.at(lab + "-replayed.json");
  const auto r = testing::run_cglab("shot " + lab + " --size " + std::to_string(width) + "x" + std::to_string(kHeight) +
                                        (panel ? " --panel" : "") + sets + " --replay '" + recording + "' --inspect '" +
                                        json + "' -o '" + png + "' -q",
                                    folder.at("run"), "env -u DISPLAY -u WAYLAND_DISPLAY EGL_PLATFORM=surfaceless");
  EXPECT_EQ(r.status, 0) << r.err;
  Outcome out;
  out.json = testing::read_whole_file(json);
  if (r.status == 0) out.image = read_image(png);
  return out;
}

std::vector<std::string> lab_names() {
  std::vector<std::string> names;
  for (const LabInfo& info : labs()) names.emplace_back(info.name);
  return names;
}

class RecordingProperty : public ::testing::TestWithParam<std::string> {
 protected:
  void expect_same(const Outcome& live, const std::string& recording, const std::string& what) {
    const std::string& lab = GetParam();
    const Outcome again = replayed(lab, recording, true, folder_);
    EXPECT_EQ(again.json, live.json) << what << ": the replay's state differs from the session's; recording "
                                     << recording << ":\n"
                                     << testing::read_whole_file(recording).substr(0, 4000);
    EXPECT_EQ(again.image.pixels, live.image.pixels) << what << ": the replay's picture differs";
    // Without the panel, at the view's size: the same state, and the view as the session drew it
    // (its labels and teaching windows are ImGui's, drawn with the panel, so not in either).
    const Outcome bare = replayed(lab, recording, false, folder_);
    EXPECT_EQ(bare.json, live.json) << what << " (replayed without the panel)";
    EXPECT_EQ(bare.image.width, live.view.width);
    EXPECT_TRUE(bare.image.pixels == live.view.pixels) << what << " (replayed without the panel)";
  }
  testing::ScratchFolder folder_{"cglab-recording-property"};
};

// Hundreds of random events: keys, panel clicks, view gestures, over 120 frames.
TEST_P(RecordingProperty, ARandomSessionReplaysToTheSameStateAndPicture) {
  const std::string lab = GetParam();
  const std::uint64_t seed = std::hash<std::string>{}(lab) ^ 20261225u;
  std::mt19937_64 random(seed);
  std::vector<std::string> keys;
  {
    const auto model = create_lab_model(lab);
    keys = session_keys(model->controls());
  }
  ASSERT_FALSE(keys.empty());
  const auto pick = [&](int n) { return static_cast<int>(random() % static_cast<std::uint64_t>(n)); };
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(random() % 10000) / 10000.0;
  };
  std::vector<MouseEvent> gesture;  // the rest of a view gesture, one event a frame
  bool panel_release_due = false;
  float panel_x = 0, panel_y = 0;
  int events = 0;
  const Script script = [&](long long, const DockLayout& layout, PanelPointer& pointer, LabHost& host) {
    const auto give = [&](const MouseEvent& e, bool over_panel) {
      try {
        host.mouse(e, over_panel, layout.view_width, kHeight, 1.0f, 1.0f);
      } catch (const std::exception&) {  // an action the lab refuses now: not an event
      }
    };
    if (panel_release_due) {  // the click's release, the frame after its press
      PanelMouse m{PanelMouse::Type::Release, panel_x, panel_y};
      pointer.push(m);
      MouseEvent e;
      e.type = MouseEvent::Type::Release, e.x = panel_x, e.y = kHeight - panel_y;
      give(e, true);
      panel_release_due = false;
      ++events;
      return;
    }
    if (!gesture.empty()) {
      give(gesture.front(), false);
      gesture.erase(gesture.begin());
      ++events;
      return;
    }
    const int kind = pick(10);
    if (kind < 4) {  // keys, one to three
      for (int n = 1 + pick(3); n > 0; --n, ++events) try {
          host.key(keys[static_cast<std::size_t>(pick(static_cast<int>(keys.size())))]);
        } catch (const std::exception&) {
        }
    } else if (kind < 6) {  // a click on the panel (its press now, its release next frame)
      panel_x = static_cast<float>(uniform(layout.view_width + 8, kWidth - 8));
      panel_y = static_cast<float>(uniform(30, kHeight - 10));
      pointer.push(PanelMouse{PanelMouse::Type::Move, panel_x, panel_y});
      pointer.push(PanelMouse{PanelMouse::Type::Press, panel_x, panel_y});
      MouseEvent e;
      e.type = MouseEvent::Type::Press, e.x = panel_x, e.y = kHeight - panel_y;
      give(e, true);
      panel_release_due = true;
      ++events;
    } else if (kind < 9) {  // a drag in the view: left, shift-left or right; press, moves, release
      MouseEvent e;
      e.button = kind == 8 ? 1 : 0;
      e.shift = kind == 7;
      e.x = uniform(10, layout.view_width - 10), e.y = uniform(10, kHeight - 10);
      e.type = MouseEvent::Type::Press;
      give(e, false);
      ++events;
      for (int n = 1 + pick(4); n > 0; --n) {
        e.type = MouseEvent::Type::Move;
        e.x = std::clamp(e.x + uniform(-40, 40), 1.0, layout.view_width - 1.0);
        e.y = std::clamp(e.y + uniform(-40, 40), 1.0, kHeight - 1.0);
        gesture.push_back(e);
      }
      e.type = MouseEvent::Type::Release;
      gesture.push_back(e);
    } else {  // the wheel
      MouseEvent e;
      e.type = MouseEvent::Type::Scroll;
      e.x = uniform(10, layout.view_width - 10), e.y = uniform(10, kHeight - 10);
      e.scroll = pick(2) ? 1 : -1;
      give(e, false);
      ++events;
    }
  };
  const std::string recording = folder_.at(lab + ".replay");
  const Outcome live = run_live(lab, 240, recording, script);
  EXPECT_GE(events, 200) << "a session of hundreds of events";
  expect_same(live, recording, "random session (seed " + std::to_string(seed) + ")");
}

// Every declared action (but those that write files or open a chooser) once, then every
// parameter set once to another value in its range: recorded and replayed, the same.
TEST_P(RecordingProperty, EachActionAndParameterRoundTrips) {
  const std::string lab = GetParam();
  std::vector<std::string> actions, assignments;
  {
    const auto model = create_lab_model(lab);
    for (const Action& a : model->controls().actions())
      if (a.argument.empty() && !a.file_output && !a.file_input && a.opens_chooser_of.empty())
        actions.push_back(a.name);
    for (const Parameter& p : model->controls().parameters()) {
      std::string value;
      const auto lerp = [&](double t) { return format_short_number(p.min + (p.max - p.min) * t); };
      switch (p.kind) {
        case ParameterKind::Number:
          value = lerp(0.37);
          break;
        case ParameterKind::Integer:  // near the bottom: a count of a million would be slow
          value = std::to_string(static_cast<long long>(p.min) + (p.max > p.min ? 1 : 0));
          break;
        case ParameterKind::Boolean:
          value = p.default_value == "true" ? "false" : "true";
          break;
        case ParameterKind::Vector3:
          value = lerp(0.3) + "," + lerp(0.55) + "," + lerp(0.7);
          break;
        case ParameterKind::Color:
          value = "0.3,0.5,0.7";
          break;
        case ParameterKind::Choice:
          value = p.options.size() > 1 ? p.options[1] : p.options[0];
          break;
      }
      if (p.key != "count" && p.key != "threads") assignments.push_back(p.key + "=" + value);
    }
  }
  std::size_t next = 0;
  const Script script = [&](long long, const DockLayout&, PanelPointer&, LabHost& host) {
    if (next >= actions.size() + assignments.size()) return;
    try {
      if (next < actions.size())
        host.controls().invoke(actions[next]);
      else
        host.controls().set(assignments[next - actions.size()]);
    } catch (const std::exception&) {  // refused now (no inspected pixel, no curve): not an event
    }
    ++next;
  };
  const std::string recording = folder_.at(lab + "-each.replay");
  const Outcome live =
      run_live(lab, static_cast<long long>(actions.size() + assignments.size()) + 3, recording, script);
  expect_same(live, recording, "each action and parameter");
}

INSTANTIATE_TEST_SUITE_P(Labs, RecordingProperty, ::testing::ValuesIn(lab_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace cglab
