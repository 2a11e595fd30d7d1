// Replays are data (docs/reference.md, "Labs in a window and headless"): every event is
// validated before the first frame and refused as FILE:LINE; actions declared writes_file() run
// from a replay only with --allow-writes; a file-reading action never opens a FIFO. Checked on
// validate_replay itself and through `cglab shot` / `cglab gui`.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/lab_session.h"
#include "core/controls.h"
#include "core/error.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using testing::read_whole_file;
using testing::write_whole_file;

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    controls_.number("dt", &dt_, 0.001, 1, "time step");
    controls_.action("go", "g", "go", [this] { ++runs_; });
    controls_.action_with_argument("save", "PATH", "write a file", [this](std::string_view) { ++runs_; }).writes_file();
    controls_.action_with_argument("load", "PATH", "read a file", [this](std::string_view) { ++runs_; }).reads_file();
  }
  std::string at(const std::string& name) const { return folder_.at(name); }

  // The InputError validate_replay throws for `text` (a replay file), or "" when it accepts it.
  std::string refusal(const std::string& text, ReplayRules rules = {}) {
    const std::string path = at("session.replay");
    write_whole_file(path, text);
    try {
      validate_replay(path, read_replay(path), controls_, rules);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      return std::to_string(e.line()) + ": " + e.message();
    }
    return "";
  }
  testing::CommandResult cglab(const std::string& arguments) const {
    return testing::run_cglab(arguments, at("run"), "env -u DISPLAY -u WAYLAND_DISPLAY timeout 60");
  }

  // A particles shot replaying `text`, whose line `line` runs `action` writing `target`: refused
  // without --allow-writes (nothing written, no picture), run with it.
  void expect_write_refused_unless_allowed(const std::string& text, int line, const std::string& action,
                                           const std::string& target) const {
    const std::string replay = at("save.replay"), png = at("shot.png");
    write_whole_file(replay, text);
    auto refused = cglab("shot particles --size 64x48 --replay '" + replay + "' -o '" + png + "'");
    EXPECT_EQ(refused.status, 1);
    EXPECT_EQ(refused.err, "cglab: " + replay + ":" + std::to_string(line) + ": action '" + action +
                               "' writes a file; a replay may run it only with --allow-writes\n");
    EXPECT_FALSE(fs::exists(target));
    EXPECT_FALSE(fs::exists(png));
    auto allowed = cglab("shot particles --size 64x48 --replay '" + replay + "' --allow-writes -o '" + png + "'");
    EXPECT_EQ(allowed.status, 0) << allowed.err;
    EXPECT_TRUE(fs::exists(target));
    EXPECT_TRUE(fs::exists(png));
  }

  testing::ScratchFolder folder_{"cglab-replay"};
  const fs::path& dir_ = folder_.path();
  Controls controls_;
  double dt_ = 0.01;
  int runs_ = 0;
};

TEST_F(Replay, EveryEventIsCheckedAtItsLineWithoutRunningAny) {
  EXPECT_EQ(refusal("0 action go\n0 set dt=0.5\n"), "");
  EXPECT_EQ(refusal("0 action go\n# a comment\n7 action no-such-action\n"),
            "3: unknown action 'no-such-action' (see --list-actions)");
  EXPECT_EQ(refusal("0 set dt=5\n").substr(0, 19), "1: parameter 'dt': ");
  EXPECT_EQ(refusal("0 set nothing=1\n").substr(0, 30), "1: unknown parameter 'nothing'");
  EXPECT_EQ(refusal("0 action go:now\n"), "1: action 'go' takes no argument");
  EXPECT_EQ(refusal("0 action load\n"), "1: action 'load' needs an argument: load:PATH");
  EXPECT_EQ(runs_, 0);
  EXPECT_EQ(dt_, 0.01);  // validation changed nothing
}

TEST_F(Replay, EventsAfterTheLastFrameAreRefused) {
  EXPECT_EQ(refusal("0 action go\n9 action go\n", {false, 10}), "");
  EXPECT_EQ(refusal("0 action go\n10 action go\n", {false, 10}),
            "2: frame 10 is never drawn (frames 0 to 9 are; see --frames)");
  EXPECT_EQ(refusal("1000000 action go\n", {false, -1}), "");  // a window without --frames has no last frame
}

TEST_F(Replay, FileWritingActionsNeedAllowWrites) {
  const std::string target = at("written.txt");
  EXPECT_EQ(refusal("0 action go\n1 action save:" + target + "\n"),
            "2: action 'save' writes a file; a replay may run it only with --allow-writes");
  EXPECT_EQ(refusal("0 action save:" + target + "\n", {true, -1}), "");
  EXPECT_EQ(refusal("0 action save:" + at("nope/x.txt") + "\n", {true, -1}).substr(0, 3), "1: ");  // folder checked too
  EXPECT_FALSE(fs::exists(target));
}

TEST_F(Replay, FileReadingActionsNeedARegularFile) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0644), 0);
  write_whole_file(at("file.txt"), "x");
  EXPECT_EQ(refusal("0 action load:" + at("file.txt") + "\n"), "");
  EXPECT_EQ(refusal("0 action load:" + at("pipe") + "\n"),
            "1: action 'load': " + at("pipe") + " is not a regular file");
  EXPECT_EQ(refusal("0 action load:" + at("missing") + "\n"),
            "1: action 'load': " + at("missing") + ": No such file or directory");
  EXPECT_EQ(refusal("0 action load:" + dir_.string() + "\n"),
            "1: action 'load': " + dir_.string() + " is not a regular file");
}

TEST_F(Replay, ApplyingAReplayedEventNamesItsLine) {
  write_whole_file(at("r"), "0 action go\n");
  std::vector<ReplayEvent> events = read_replay(at("r"));
  events[0].event = "action gone";  // stands for a failure only running can find
  try {
    apply_replay_event(at("r"), controls_, events[0]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), at("r") + ":1: unknown action 'gone' (see --list-actions)");
  }
}

TEST_F(Replay, ShotRefusesACurveSaveFromAReplayUnlessAllowed) {
  const std::string curve = at("saved.curve");
  expect_write_refused_unless_allowed("# tries to write a file\n0 action curve.save:" + curve + "\n", 2, "curve.save",
                                      curve);
  // The saved curve is the lab's curve: the asset's points, one set a line.
  std::ifstream asset(std::string(CGLAB_SOURCE_DIR) + "/assets/curves/particles_animation.curve"), saved(curve);
  auto data_lines = [](std::ifstream& in) {
    int n = 0;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') ++n;
    return n;
  };
  EXPECT_EQ(data_lines(saved), data_lines(asset));
}

// The particles lab's Save config as… writes a file: refused from a replay unless allowed; its
// Open config… only reads, and replays without permission.
TEST_F(Replay, ShotRefusesAConfigSaveFromAReplayUnlessAllowed) {
  const std::string config = at("saved.config"), replay = at("load.replay");
  expect_write_refused_unless_allowed("0 action config.save:" + config + "\n", 1, "config.save", config);
  write_whole_file(replay, "0 action config.load:" + config + "\n");
  auto opened = cglab("shot particles --size 64x48 --replay '" + replay + "' -o '" + at("opened.png") + "'");
  EXPECT_EQ(opened.status, 0) << opened.err;
}

TEST_F(Replay, ShotValidatesTheWholeReplayBeforeTheFirstFrame) {
  const std::string replay = at("bad.replay"), png = at("shot.png");
  for (const auto& [text, message] : {
           std::pair<std::string, std::string>{"0 action +X\n5 action no-such-action\n",
                                               ":2: unknown action 'no-such-action'"},
           {"0 action +X\n0 set camera.elevation=500\n",
            ":2: parameter 'camera.elevation': expected a value from -89 to 89"},
           {"0 action +X\n50 action +Y\n", ":2: frame 50 is never drawn (frames 0 to 9 are; see --frames)"},
       }) {
    SCOPED_TRACE(text);
    write_whole_file(replay, text);
    const auto r = cglab("shot rotations --size 64x48 --frames 10 --replay '" + replay + "' -o '" + png + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("cglab: " + replay + message, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(png));
  }
}

TEST_F(Replay, ACurveLoadOfAFifoIsRefusedNotAwaited) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0644), 0);
  const std::string replay = at("fifo.replay");
  write_whole_file(replay, "0 action curve.load:" + at("pipe") + "\n");
  const auto start = std::chrono::steady_clock::now();
  const auto r = cglab("shot particles --size 64x48 --replay '" + replay + "' -o '" + at("shot.png") + "'");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0);
  EXPECT_EQ(r.status, 1);  // `timeout` would make it 124
  EXPECT_EQ(r.err, "cglab: " + replay + ":1: action 'curve.load': " + at("pipe") + " is not a regular file\n");
}

TEST_F(Replay, GuiValidatesTheReplayBeforeItLooksForADisplay) {
  const std::string replay = at("save.replay");
  write_whole_file(replay, "0 action curve.save:" + at("x.curve") + "\n");
  const auto r = cglab("gui particles --replay '" + replay + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "cglab: " + replay +
                       ":1: action 'curve.save' writes a file; a replay may run it only with --allow-writes\n");
}

TEST_F(Replay, ARecordingPathIsCheckedBeforeTheWindow) {
  // (That a killed window keeps its recording is app_window_tests' WindowKeys test.)
  const auto refused = cglab("gui raster --record '" + at("nope/session.replay") + "'");
  EXPECT_EQ(refused.status, 1);
  EXPECT_EQ(refused.err,
            "cglab: " + at("nope/session.replay") + ": cannot write: the folder '" + at("nope") + "' does not exist\n");
}

}  // namespace
}  // namespace cglab
