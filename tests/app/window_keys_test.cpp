// The real window driven as a student drives it: cglab under Xvfb, keys typed with
// xdotool through the X server and GLFW's key path, the session recorded with --record. Skips
// when xvfb-run or xdotool is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/image.h"
#include "support/decoded_video.h"
#include "support/registered_labs.h"
#include "support/run_command.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

struct Session {
  int status = -1;
  std::vector<std::string> events;  // the recording's "FRAME EVENT" lines, frames dropped, its end left out
  bool ended = false;               // the recording has its end line (the window closed, not killed)
  std::string log;
};

// Opens cglab with `arguments`, waits for its window, types `keys` (xdotool key names, one call
// each, so every key is its own press; "click X Y" moves the pointer to window pixel (X, Y) and
// clicks the left button in one go), then Ctrl+Q — which must close the window by itself.
enum class Ending { kCtrlQ, kKill, kByItself };

struct Drive {
  std::string arguments;  // "gui raster", "" for the launcher
  std::vector<std::string> keys;
  Ending ending = Ending::kCtrlQ;
  fs::path home;                 // XDG_CONFIG_HOME and XDG_PICTURES_DIR live here; empty: a fresh folder
  std::string size = "900x600";  // --size; empty: none (the remembered size)
  double pause = 0.15;           // seconds after each key
  std::string keep_recording;    // where the recording is copied before the session's folder goes
  fs::path cwd;                  // the folder cglab starts in; empty: the test's own
  std::string environment;       // "NAME=VALUE ..." for cglab alone
};

// A fresh folder of this test process under the system's temporary one ("cglab-keys-NAME-PID").
fs::path scratch_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cglab-keys-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

Session drive(const Drive& d) {
  static int counter = 0;
  const fs::path dir =
      fs::temp_directory_path() / ("cglab-keys-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::create_directories(dir);
  const fs::path home = d.home.empty() ? dir : d.home;
  const std::string record = (dir / "session.replay").string(), log = (dir / "log.txt").string();
  std::string script = (d.cwd.empty() ? std::string() : "cd '" + d.cwd.string() + "' && ") +
                       (d.environment.empty() ? std::string() : "env " + d.environment + " ") + "'" CGLAB_BINARY "' " +
                       d.arguments + (d.size.empty() ? "" : " --size " + d.size) + " --record '" + record +
                       "' & pid=$!; " +
                       "wid=$(timeout 60 xdotool search --sync --onlyvisible --name cglab | head -n1); " +
                       "xdotool mousemove --window \"$wid\" 20 300; sleep 0.5; ";
  char pause[32];
  std::snprintf(pause, sizeof pause, "%.2f", d.pause);
  // "click X Y": the left button at window pixel (X, Y); "xdotool ...": that command as it is
  // ($wid is the window); anything else: a key.
  for (const auto& k : d.keys)
    script += (k.rfind("click ", 0) == 0     ? "xdotool mousemove --window \"$wid\" " + k.substr(6) + " click 1"
               : k.rfind("xdotool ", 0) == 0 ? k
                                             : "xdotool key --delay 60 " + k) +
              "; sleep " + pause + "; ";
  if (d.ending == Ending::kKill)
    script += "sleep 0.5; kill -9 $pid; wait $pid; exit 0";
  else
    script +=
        std::string(d.ending == Ending::kCtrlQ ? "xdotool key ctrl+q; " : "") +
        "timeout 60 sh -c \"while kill -0 $pid 2>/dev/null; do sleep 0.1; done\" || { kill $pid; exit 9; }; wait $pid";
  const std::string command = "env -u WAYLAND_DISPLAY XDG_CONFIG_HOME='" + (home / "config").string() +
                              "' XDG_PICTURES_DIR='" + (home / "pictures").string() +
                              "' xvfb-run -a -s '-screen 0 1400x900x24' sh -c '" +
                              [&] {
                                std::string quoted;
                                for (char c : script) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
                                return quoted;
                              }() +
                              "' >'" + log + "' 2>&1";
  Session s;
  const int raw = std::system(command.c_str());
  s.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
  s.log = cglab::testing::read_whole_file(log);
  if (!d.keep_recording.empty() && fs::exists(record))
    fs::copy_file(record, d.keep_recording, fs::copy_options::overwrite_existing);
  std::istringstream lines(cglab::testing::read_whole_file(record));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto space = line.find(' ');
    const std::string event = space == std::string::npos ? line : line.substr(space + 1);
    if (event == "end")
      s.ended = true;
    else
      s.events.push_back(event);
  }
  fs::remove_all(dir);
  return s;
}

// `lab` empty: the launcher.
Session drive(const std::string& lab, const std::vector<std::string>& keys, Ending ending = Ending::kCtrlQ) {
  Drive d;
  d.arguments = lab.empty() ? std::string() : "gui " + lab;
  d.keys = keys;
  d.ending = ending;
  return drive(d);
}

class WindowKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("xvfb-run") || !have("xdotool"))
      GTEST_SKIP() << "needs xvfb-run and xdotool (apt-get install xvfb xdotool)";
  }
};

TEST_F(WindowKeys, SpacePausesParticlesAndCtrlQQuits) {
  const Session s = drive("particles", {"space", "space"});
  ASSERT_EQ(s.status, 0) << "Ctrl+Q did not close the window by itself\n" << s.log;
  const std::vector<std::string> expected = {"action pause", "action pause"};
  EXPECT_EQ(s.events, expected) << s.log;
  EXPECT_TRUE(s.ended) << "a window closed by Ctrl+Q ends its recording";
}

// Tab flies the other helicopter and nothing else: ImGui must not take keyboard focus with it, so
// the keys after it still reach the lab (before: later keys edited a focused slider).
TEST_F(WindowKeys, TabSelectsTheOtherHelicopterAndLeavesTheKeysToTheLab) {
  const Session s = drive("flight", {"Tab", "s", "Tab", "w", "minus"});
  ASSERT_EQ(s.status, 0) << s.log;
  const std::vector<std::string> expected = {"action select", "action pitch+", "action select", "action pitch-",
                                             "action camera.distance+"};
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
  EXPECT_FALSE(s.ended);
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The launcher from the keyboard: 2 opens the rotations lab, x turns the helicopters, Esc goes
// back, Down Down Enter opens the flight lab, Esc and Esc again quit.
TEST_F(WindowKeys, LauncherOpensLabsByNumberAndArrowsAndEscQuits) {
  const Session s =
      drive("", {"2", "x", "Escape", "Down", "Down", "Return", "Tab", "Escape", "Escape"}, Ending::kByItself);
  ASSERT_EQ(s.status, 0) << "Esc in the launcher did not quit\n" << s.log;
  const std::vector<std::string> expected = {"action +X", "action select"};
  EXPECT_EQ(s.events, expected) << s.log;
}

// Every lab has its number key, the sixth included (app/launcher_input.h): 6 opens the homework
// lab, Right shows its next step; Esc, then Up from the first lab wraps to the last, Enter opens
// it again, where n toggles the normals.
TEST_F(WindowKeys, LauncherNumbersReachTheSixthLabAndUpWrapsToIt) {
  const Session s = drive("", {"6", "Right", "Escape", "Up", "Return", "n", "Escape", "Escape"}, Ending::kByItself);
  ASSERT_EQ(s.status, 0) << "Esc in the launcher did not quit\n" << s.log;
  const std::vector<std::string> expected = {"action step.next", "action normals.toggle"};
  EXPECT_EQ(s.events, expected) << s.log;
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The key table `--describe-markdown` prints: every (key, action) of the lab, in declaration order.
std::vector<std::pair<std::string, std::string>> declared_keys(const std::string& lab) {
  const auto r = cglab::testing::run_cglab("shot " + lab + " --describe-markdown",
                                           (fs::temp_directory_path() / "cglab-keys-describe").string());
  std::vector<std::pair<std::string, std::string>> keys;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line) && !line.empty();) {
    // | `k` | `name` | help |
    if (line.rfind("| `", 0) != 0) continue;
    const auto key_end = line.find("` |", 3);
    const auto name_start = line.find("| `", key_end) + 3;
    const auto name_end = line.find('`', name_start);
    keys.emplace_back(line.substr(3, key_end - 3), line.substr(name_start, name_end - name_start));
  }
  return keys;
}

// Action::key spelling -> the X keysym xdotool types.
std::string keysym(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"+", "plus"},       {"-", "minus"},       {".", "period"},      {",", "comma"},
      {"/", "slash"},      {"=", "equal"},       {"[", "bracketleft"}, {"]", "bracketright"},
      {"<", "less"},       {">", "greater"},     {"*", "asterisk"},    {"Space", "space"},
      {"PageUp", "Prior"}, {"PageDown", "Next"}, {"Enter", "Return"},  {"Backspace", "BackSpace"}};
  for (const auto& [spelled, sym] : names)
    if (key == spelled) return sym;
  return key;
}

// Every key of every lab's key table, typed through the X server into GLFW's key path, acts: the
// recording holds each key's action, in order — one window per lab, closed with Ctrl+Q.
TEST_F(WindowKeys, EveryDeclaredKeyOfEveryLabActsAndCtrlQQuitsEveryLab) {
  const auto names = cglab::testing::registered_labs((fs::temp_directory_path() / "cglab-keys-labs").string());
  ASSERT_GE(names.size(), 6u);
  for (const std::string& lab : names) {
    SCOPED_TRACE(lab);
    std::vector<std::string> keys, expected;
    for (const auto& [key, action] : declared_keys(lab)) {
      keys.push_back("'" + keysym(key) + "'");
      expected.push_back("action " + action);
    }
    ASSERT_GE(keys.size(), 5u) << "no key table for " << lab;
    Drive d;
    d.arguments = "gui " + lab;
    d.keys = keys;
    d.pause = 0.1;
    const Session s = drive(d);
    EXPECT_EQ(s.status, 0) << "Ctrl+Q did not close the " << lab << " lab\n" << s.log;
    // Each key is its action alone: what the action sets through the lab's controls is not an
    // event of its own (a replay would do it twice).
    EXPECT_EQ(s.events, expected) << s.log;
  }
}

std::vector<fs::path> pictures(const fs::path& home) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(home / "pictures" / "cglab", ec)) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

// Esc and reopening a lab finds it as it was left; Ctrl+S saves the view alone (not the panel) at
// the window's resolution into $XDG_PICTURES_DIR/cglab and says where.
TEST_F(WindowKeys, ALabKeepsItsStateAcrossEscAndCtrlSSavesTheViewAlone) {
  const fs::path home = scratch_folder("state");
  Drive d;
  d.home = home;
  d.keys = {"1", "r", "r", "ctrl+s", "Escape", "1", "ctrl+s"};
  d.pause = 0.4;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  const auto saved = pictures(home);
  ASSERT_EQ(saved.size(), 2u) << s.log;
  EXPECT_NE(s.log.find("image saved to " + (home / "pictures" / "cglab").string()), std::string::npos) << s.log;
  const Image before = read_image(saved[0].string()), after = read_image(saved[1].string());
  EXPECT_EQ(before.width, 900 - 360) << "the view alone: the window less the docked panel";
  EXPECT_EQ(before.height, 600);
  EXPECT_EQ(before.pixels, after.pixels) << "the triangles drawn before Esc are gone after reopening";
  // ... and they are there at all: a fresh raster lab's view is another picture.
  fs::remove_all(home / "pictures");
  Drive fresh;
  fresh.home = home;
  fresh.arguments = "gui raster";
  fresh.keys = {"ctrl+s"};
  fresh.pause = 0.4;
  ASSERT_EQ(drive(fresh).status, 0);
  const auto fresh_saved = pictures(home);
  ASSERT_EQ(fresh_saved.size(), 1u);
  EXPECT_NE(read_image(fresh_saved[0].string()).pixels, before.pixels);
  fs::remove_all(home);
}

// F12 saves the whole window into screenshots/ of the folder cglab was started in, and says where
// with an absolute path (the user need not know which folder that was).
TEST_F(WindowKeys, F12SaysTheAbsolutePathOfTheScreenshot) {
  const fs::path home = scratch_folder("f12");
  Drive d;
  d.home = home;
  d.cwd = home;
  d.arguments = "gui raster";
  d.keys = {"F12"};
  d.pause = 0.4;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  const std::string said = "saved " + (home / "screenshots" / "cglab-raster-").string();
  const auto at = s.log.find(said);
  ASSERT_NE(at, std::string::npos) << s.log;
  const std::string path = s.log.substr(at + 6, s.log.find('\n', at) - at - 6);
  EXPECT_TRUE(fs::path(path).is_absolute()) << path;
  EXPECT_TRUE(fs::exists(path)) << path;
  fs::remove_all(home);
}

// The window's size and the panel's state are remembered in $XDG_CONFIG_HOME/cglab/window.conf; a
// corrupt file costs one warning line and the defaults, never the session.
TEST_F(WindowKeys, WindowSizeAndPanelAreRememberedAndACorruptFileIsIgnored) {
  const fs::path home = scratch_folder("settings");
  const fs::path conf = home / "config" / "cglab" / "window.conf";
  Drive first;
  first.home = home, first.arguments = "gui raster", first.size = "700x450", first.keys = {"F2"};
  ASSERT_EQ(drive(first).status, 0);
  const std::string written = cglab::testing::read_whole_file(conf.string());
  EXPECT_NE(written.find("width 700\n"), std::string::npos) << written;
  EXPECT_NE(written.find("height 450\n"), std::string::npos) << written;
  EXPECT_NE(written.find("panel_shown 0\n"), std::string::npos) << written;
  // Reopened without --size: 700x450 again, and no panel, so the saved view is the whole window.
  Drive second;
  second.home = home, second.arguments = "gui raster", second.size = "", second.keys = {"ctrl+s"}, second.pause = 0.4;
  ASSERT_EQ(drive(second).status, 0);
  const auto saved = pictures(home);
  ASSERT_EQ(saved.size(), 1u);
  const Image view = read_image(saved[0].string());
  EXPECT_EQ(view.width, 700);
  EXPECT_EQ(view.height, 450);
  cglab::testing::write_whole_file(conf.string(), "width banana\n\x01\x02 junk\n");
  Drive third;
  third.home = home, third.arguments = "gui raster";
  const Session s = drive(third);
  EXPECT_EQ(s.status, 0) << s.log;
  int warnings = 0;
  std::istringstream lines(s.log);
  for (std::string line; std::getline(lines, line);) warnings += line.find("warning") != std::string::npos;
  EXPECT_EQ(warnings, 1) << s.log;
  EXPECT_NE(s.log.find("window.conf"), std::string::npos) << s.log;
  EXPECT_NE(cglab::testing::read_whole_file(conf.string()).find("width 900\n"), std::string::npos)
      << "rewritten whole at exit";
  fs::remove_all(home);
}

// The mouse as a student uses it: a panel button clicked where the panel drew it (the headless
// panel's --panel-items at the same size) acts once, and a click in the frame buffer right after
// it — the move and the press in one batch of events, so ImGui's last answer still says "over the
// panel" — is a vertex, as are the two after it; a click on the panel is never one.
TEST_F(WindowKeys, PanelButtonsActAndAClickRightAfterThePanelReachesTheView) {
  const fs::path dir = scratch_folder("mouse");
  const auto shot = cglab::testing::run_cglab("shot raster --panel --size 900x600 -o '" + (dir / "p.png").string() +
                                                  "' --panel-items '" + (dir / "items.txt").string() + "'",
                                              (dir / "shot").string(), "env EGL_PLATFORM=surfaceless");
  ASSERT_EQ(shot.status, 0) << shot.err;
  std::string random_at;
  std::istringstream items(cglab::testing::read_whole_file((dir / "items.txt").string()));
  for (std::string line; std::getline(items, line);)
    if (line.rfind("random ", 0) == 0) random_at = line.substr(7);
  fs::remove_all(dir);
  ASSERT_FALSE(random_at.empty()) << "the raster panel draws a Random button";
  const auto comma = random_at.find(',');
  const int x = static_cast<int>(std::stod(random_at.substr(0, comma)));
  const int y = static_cast<int>(std::stod(random_at.substr(comma + 1)));
  Drive d;
  d.arguments = "gui raster";
  // The last click: on the panel (the Random button's column), below everything it draws.
  d.keys = {"click " + std::to_string(x) + " " + std::to_string(y), "click 200 300", "click 450 420", "click 300 150",
            "click " + std::to_string(x) + " 580"};
  d.pause = 0.3;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  std::vector<std::string> actions;
  for (const auto& e : s.events)
    if (e.rfind("action ", 0) == 0) actions.push_back(e.substr(0, e.find(':')));
  const std::vector<std::string> expected = {"action random panel", "action click", "action click", "action click"};
  EXPECT_EQ(actions, expected) << s.log;
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The recording property through the real window (docs/controls-window.md "Recording and
// replaying"): per lab, a seeded random session typed and clicked with xdotool through the X
// server — keys of the lab's table, clicks on the docked panel, drags, shift-drags and right clicks
// in the view, the wheel — with --fixed-step (1/60 s a frame, as shot steps); its recording
// replayed by `shot --replay` at the view's size gives the state the window wrote at exit
// (--inspect), and, for the labs that are still by then, the view Ctrl+S saved.
TEST_F(WindowKeys, ARandomWindowSessionReplaysToTheStateAndViewOfTheSession) {
  const auto names = cglab::testing::registered_labs((fs::temp_directory_path() / "cglab-keys-labs").string());
  ASSERT_GE(names.size(), 6u);
  const fs::path dir = fs::temp_directory_path() / ("cglab-window-session-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string& lab : names) {
    SCOPED_TRACE(lab);
    std::vector<std::string> keys;
    for (const auto& [key, action] : declared_keys(lab))
      // Not the file choosers (a modal dialog), nor what would stop the picture being still.
      if (action.rfind("choose", 0) != 0 && action != "pause" && action != "animate.toggle" && action != "open-scene")
        keys.push_back("'" + keysym(key) + "'");
    std::uint64_t state = std::hash<std::string>{}(lab) ^ 0x5eedu;
    const auto pick = [&state](int n) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(n));
    };
    // The window is 900x600; the view is its left 540 pixels, the panel the rest.
    std::vector<std::string> steps;
    int events = 0;
    while (events < 120) {
      const int kind = pick(10);
      const std::string at = std::to_string(20 + pick(500)) + " " + std::to_string(20 + pick(560));
      if (kind < 4) {
        steps.push_back(keys[static_cast<std::size_t>(pick(static_cast<int>(keys.size())))]);
        ++events;
      } else if (kind < 6) {
        steps.push_back("click " + std::to_string(560 + pick(320)) + " " + std::to_string(40 + pick(540)));
        ++events;
      } else if (kind < 9) {
        const std::string button = kind == 8 ? "3" : "1";
        std::string drag = std::string(kind == 7 ? "xdotool keydown shift; " : "") +
                           "xdotool mousemove --window \"$wid\" " + at + " mousedown " + button;
        for (int n = 1 + pick(3); n > 0; --n)
          drag += " sleep 0.03 mousemove_relative -- " + std::to_string(pick(60) - 30) + " " +
                  std::to_string(pick(60) - 30);
        drag += " sleep 0.03 mouseup " + button + (kind == 7 ? "; xdotool keyup shift" : "");
        steps.push_back(drag);
        events += 3;
      } else {
        steps.push_back("xdotool mousemove --window \"$wid\" " + at + " click " + (pick(2) ? "4" : "5"));
        ++events;
      }
    }
    // Still for a moment, then the view saved.
    steps.push_back("xdotool mousemove --window \"$wid\" 899 599; sleep 1.5; xdotool key ctrl+s; sleep 0.8");
    const fs::path home = dir / lab;
    fs::create_directories(home);
    const std::string recording = (dir / (lab + ".replay")).string(), live_json = (dir / (lab + "-live.json")).string();
    Drive d;
    d.home = home;
    d.arguments = "gui " + lab + " --fixed-step --inspect '" + live_json + "'";
    d.keys = steps;
    d.pause = 0.05;
    d.keep_recording = recording;
    const Session s = drive(d);
    ASSERT_EQ(s.status, 0) << s.log;
    ASSERT_TRUE(s.ended) << s.log;
    const auto saved = pictures(home);
    ASSERT_EQ(saved.size(), 1u) << s.log;
    const std::string replay_json = (dir / (lab + "-replay.json")).string(), png = (dir / (lab + ".png")).string();
    const auto r = cglab::testing::run_cglab(
        "shot " + lab + " --size 540x600 --replay '" + recording + "' --inspect '" + replay_json + "' -o '" + png + "'",
        (dir / "shot").string(), "env EGL_PLATFORM=surfaceless");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(cglab::testing::read_whole_file(replay_json), cglab::testing::read_whole_file(live_json))
        << "the replay's state is not the window's; recording:\n"
        << cglab::testing::read_whole_file(recording).substr(0, 3000);
    if (lab != "particles" && lab != "flight") {  // these animate on their own
      EXPECT_TRUE(read_image(png).pixels == read_image(saved[0].string()).pixels)
          << "the replayed view is not the one Ctrl+S saved";
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The file dialog in the real window: o opens the ray-casting lab's Open scene… dialog with the
// keyboard in its path field, a typed path opens that scene (the chooser's action, recorded), and
// Esc with the dialog open closes the dialog and leaves the lab where it is: the next key is the
// lab's (before, Esc went to the open path field and the dialog stayed, eating the keys).
TEST_F(WindowKeys, ATypedPathOpensASceneAndEscClosesTheDialogNotTheLab) {
  const fs::path dir = scratch_folder("dialog");
  const fs::path scene = dir / "mine.scene";
  fs::copy_file(fs::path(CGLAB_SOURCE_DIR) / "scenes" / "spheres.scene", scene, fs::copy_options::overwrite_existing);
  Drive d;
  d.arguments = "gui raytrace";
  // Return held a moment: ImGui 1.86 misses a press released within one (slow, loaded) frame.
  d.keys = {"o",
            "xdotool type --delay 40 '" + scene.string() + "'",
            "xdotool keydown Return; sleep 0.3; xdotool keyup Return",
            "o",
            "Escape",
            "v"};
  d.pause = 0.5;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  const std::vector<std::string> expected = {"action choose-scene", "action open-scene:" + scene.string() + " panel",
                                             "action choose-scene", "action next-view"};
  EXPECT_EQ(s.events, expected) << s.log;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// Ctrl+R records the view as a video in the pictures folder: started, frames, stopped, the path
// and the frames said. Decoded by ffmpeg, the video holds that many frames of the view's size
// (the window less the docked panel), the first and last equal to what `shot --replay` of the
// session renders at those frames (every frame 1/60 s on: --fixed-step, and the video's own
// fixed steps), and the red "recording" mark in the window's view is in none of them.
TEST_F(WindowKeys, CtrlRRecordsTheViewAsAVideoOfFixedSteps) {
  if (!cglab::testing::have_ffmpeg()) GTEST_SKIP() << "needs ffmpeg";
  const fs::path home = scratch_folder("video");
  const std::string recording = (home / "session.replay").string();
  Drive d;
  d.home = home;
  d.arguments = "gui particles --fixed-step";
  d.keys = {"ctrl+r", "xdotool sleep 1", "ctrl+r"};
  d.pause = 0.5;
  d.keep_recording = recording;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  const auto saved = pictures(home);
  ASSERT_EQ(saved.size(), 1u) << s.log;
  const std::string said = "video saved to " + saved[0].string() + ": ";
  const auto at = s.log.find(said);
  ASSERT_NE(at, std::string::npos) << s.log;
  int frames = 0, fps = 0;
  long long first = 0, last = 0;
  ASSERT_EQ(std::sscanf(s.log.c_str() + at + said.size(), "%d frames at %d fps (frames %lld-%lld", &frames, &fps,
                        &first, &last),
            4)
      << s.log;
  EXPECT_EQ(fps, 60);
  EXPECT_EQ(last - first + 1, frames);
  ASSERT_GE(frames, 3) << "a second of recording (a loaded machine draws few frames)";
  const int width = 900 - 360, height = 600;
  const auto decoded = cglab::testing::decode_video(saved[0].string(), width, height);
  ASSERT_EQ(static_cast<int>(decoded.size()), frames);
  for (const auto& [frame, index] : {std::pair{first, std::size_t{0}}, std::pair{last, decoded.size() - 1}}) {
    SCOPED_TRACE(frame);
    const std::string png = (home / ("frame" + std::to_string(frame) + ".png")).string();
    const auto r = cglab::testing::run_cglab("shot particles --size 540x600 --replay '" + recording + "' --frames " +
                                                 std::to_string(frame + 1) + " -o '" + png + "'",
                                             (home / "shot").string(), "env EGL_PLATFORM=surfaceless");
    ASSERT_EQ(r.status, 0) << r.err;
    const Image shot = read_image(png);
    std::vector<std::uint8_t> rgb;
    for (std::size_t k = 0; k < shot.pixels.size(); k += static_cast<std::size_t>(shot.channels))
      rgb.insert(rgb.end(), shot.pixels.begin() + static_cast<long>(k), shot.pixels.begin() + static_cast<long>(k) + 3);
    EXPECT_GT(cglab::testing::block_psnr(decoded[index], rgb, width, height), 35.0);
  }
  // The mark is red at the view's bottom right in the window; in the video that corner is the lab's.
  int red = 0;
  for (const auto& frame : decoded)
    for (int y = height - 40; y < height - 10; ++y)
      for (int x = width - 200; x < width - 10; ++x) {
        const std::uint8_t* p = &frame[(static_cast<std::size_t>(y) * width + x) * 3];
        red += p[0] > 200 && p[1] < 80 && p[2] < 80;
      }
  EXPECT_EQ(red, 0) << "the recording mark is in the video";
  fs::remove_all(home);
}

// Without the encoder, Ctrl+R says what is missing and records nothing; the session goes on.
TEST_F(WindowKeys, CtrlRWithoutFfmpegSaysWhatToInstall) {
  const fs::path home = scratch_folder("noffmpeg");
  Drive d;
  d.home = home;
  d.arguments = "gui rotations";
  d.environment = "CGLAB_FFMPEG=/nonexistent/ffmpeg";
  d.keys = {"ctrl+r", "x"};
  d.pause = 0.5;
  const Session s = drive(d);
  ASSERT_EQ(s.status, 0) << s.log;
  EXPECT_NE(s.log.find("video not recorded: video: the encoder program '/nonexistent/ffmpeg'"), std::string::npos)
      << s.log;
  EXPECT_TRUE(pictures(home).empty());
  EXPECT_EQ(s.events, std::vector<std::string>{"action +X"}) << s.log;
  fs::remove_all(home);
}

}  // namespace
}  // namespace cglab
