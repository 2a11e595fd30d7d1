// The real window driven as a student drives it (issue 16): cglab under Xvfb, keys typed with
// xdotool through the X server and GLFW's key path, the session recorded with --record. Skips
// when xvfb-run or xdotool is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) { return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0; }

struct Session {
  int status = -1;
  std::vector<std::string> events;  // the recording's "FRAME EVENT" lines, frames dropped
  std::string log;
};

// Opens `cglab gui LAB`, waits for its window, types `keys` (xdotool key names, one call each,
// so every key is its own press), then Ctrl+Q — which must close the window by itself.
enum class Ending { kCtrlQ, kKill, kByItself };

// `lab` empty: the launcher.
Session drive(const std::string& lab, const std::vector<std::string>& keys, Ending ending = Ending::kCtrlQ) {
  const fs::path dir = fs::temp_directory_path() / ("cglab-keys-" + std::to_string(::getpid()) + "-" + (lab.empty() ? "launcher" : lab));
  fs::create_directories(dir);
  const std::string record = (dir / "session.replay").string(), log = (dir / "log.txt").string();
  std::string script = "'" CGLAB_BINARY "' " + (lab.empty() ? std::string() : "gui " + lab) + " --size 900x600 --record '" + record + "' & pid=$!; " +
                       "wid=$(timeout 60 xdotool search --sync --onlyvisible --name cglab | head -n1); " +
                       "xdotool mousemove --window \"$wid\" 20 300; sleep 0.5; ";
  for (const auto& k : keys) script += "xdotool key --delay 60 " + k + "; sleep 0.15; ";
  if (ending == Ending::kKill)
    script += "sleep 0.5; kill -9 $pid; wait $pid; exit 0";
  else
    script += std::string(ending == Ending::kCtrlQ ? "xdotool key ctrl+q; " : "") +
              "timeout 60 sh -c \"while kill -0 $pid 2>/dev/null; do sleep 0.1; done\" || { kill $pid; exit 9; }; wait $pid";
  const std::string command = "env -u WAYLAND_DISPLAY XDG_CONFIG_HOME='" + (dir / "config").string() + "' xvfb-run -a -s '-screen 0 1024x768x24' sh -c '" + [&] {
    std::string quoted;
    for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted;
  }() + "' >'" + log + "' 2>&1";
  Session s;
  const int raw = std::system(command.c_str());
  s.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  s.log = cglab::testing::read_whole_file(log);
  std::istringstream lines(cglab::testing::read_whole_file(record));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    s.events.push_back(space == std::string::npos ? line : line.substr(space + 1));
  }
  fs::remove_all(dir);
  return s;
}

class WindowKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("xvfb-run") || !have("xdotool")) GTEST_SKIP() << "needs xvfb-run and xdotool (apt-get install xvfb xdotool)";
  }
};

TEST_F(WindowKeys, SpacePausesParticlesAndCtrlQQuits) {
  const Session s = drive("particles", {"space", "space"});
  ASSERT_EQ(s.status, 0) << "Ctrl+Q did not close the window by itself\n" << s.log;
  const std::vector<std::string> expected = {"action pause", "action pause"};
  EXPECT_EQ(s.events, expected) << s.log;
}

// Tab flies the other helicopter and nothing else: ImGui must not take keyboard focus with it, so
// the keys after it still reach the lab (before: later keys edited a focused slider).
TEST_F(WindowKeys, TabSelectsTheOtherHelicopterAndLeavesTheKeysToTheLab) {
  const Session s = drive("flight", {"Tab", "s", "Tab", "w", "minus"});
  ASSERT_EQ(s.status, 0) << s.log;
  const std::vector<std::string> expected = {"action select", "action pitch+", "action select", "action pitch-", "action camera.distance+"};
  EXPECT_EQ(s.events, expected) << s.log;
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// --record writes each event as it happens: a session killed with SIGKILL (no chance to save)
// keeps every event up to its last.
TEST_F(WindowKeys, RecordingSurvivesAKilledSession) {
  const Session s = drive("flight", {"Tab", "s"}, Ending::kKill);
  const std::vector<std::string> expected = {"action select", "action pitch+"};
  EXPECT_EQ(s.events, expected) << s.log;
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The launcher from the keyboard: 2 opens the rotations lab, x turns the helicopters, Esc goes
// back, Down Down Enter opens the flight lab, Esc and Esc again quit.
TEST_F(WindowKeys, LauncherOpensLabsByNumberAndArrowsAndEscQuits) {
  const Session s = drive("", {"2", "x", "Escape", "Down", "Down", "Return", "Tab", "Escape", "Escape"}, Ending::kByItself);
  ASSERT_EQ(s.status, 0) << "Esc in the launcher did not quit\n" << s.log;
  const std::vector<std::string> expected = {"action +X", "action select"};
  EXPECT_EQ(s.events, expected) << s.log;
}

}  // namespace
}  // namespace cglab
