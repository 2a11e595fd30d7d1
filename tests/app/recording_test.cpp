// A recording replays to what the user did (docs/controls-window.md "Recording and replaying"):
// each event once — an action that sets a parameter inside itself is one event, not two; a
// value the panel set is replayed exactly, with or without the panel; a context-menu choice is
// kept; a replay without --frames runs through the recording's last frame. And `--record` may
// name no other file of its run (exit 2); a file one run records into is refused to another.
// Each case failed before the recorder knew the user's events from the ones actions make.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

using testing::read_whole_file;
using testing::write_whole_file;

class Recording : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return folder_.at(name); }
  testing::CommandResult cglab(const std::string& arguments) const {
    return testing::run_cglab(arguments, at("run"),
                              "env -u DISPLAY -u WAYLAND_DISPLAY EGL_PLATFORM=surfaceless timeout 120");
  }
  // The events of a recording, comments left out.
  static std::vector<std::string> events(const std::string& path) {
    std::vector<std::string> lines;
    std::istringstream in(read_whole_file(path));
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') lines.push_back(line);
    return lines;
  }
  // `shot LAB` of `options` to a fresh PNG; its bytes.
  std::string picture(const std::string& lab, const std::string& options) {
    const std::string png = at("p" + std::to_string(pictures_++) + ".png");
    const auto r = cglab("shot " + lab + " --size 96x64 " + options + " -o '" + png + "' -q");
    EXPECT_EQ(r.status, 0) << options << "\n" << r.err;
    return read_whole_file(png);
  }

  testing::ScratchFolder folder_{"cglab-recording"};
  int pictures_ = 0;
};

// Each raytrace key whose action sets a parameter inside itself (orbit-left sets camera.azimuth,
// zoom-in camera.distance, next-scene scene, next-view view, toggle-inspector inspector) is one
// event; replayed, it acts once: the picture is the one the action alone makes.
TEST_F(Recording, AnActionThatSetsAParameterIsOneEventAndActsOnceWhenReplayed) {
  for (const std::string action : {"orbit-left", "zoom-in", "next-scene", "next-view", "toggle-inspector"}) {
    SCOPED_TRACE(action);
    const std::string script = at("script.replay"), recorded = at("recorded.replay");
    write_whole_file(script, "0 action " + action + "\n");
    const auto r = cglab("shot raytrace --size 96x64 --replay '" + script + "' --record '" + recorded + "' -o '" +
                         at("x.png") + "' -q");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(events(recorded), (std::vector<std::string>{"0 action " + action, "0 end"}));
    EXPECT_EQ(picture("raytrace", "--replay '" + recorded + "'"), picture("raytrace", "--input " + action));
  }
}

// The same from the panel's buttons: `action … panel` alone, replayed once with the panel and without.
TEST_F(Recording, APanelButtonsActionActsOnceWithAndWithoutThePanel) {
  const std::string recorded = at("panel.replay");
  write_whole_file(recorded, "3 action orbit-left panel\n5 end\n");
  EXPECT_EQ(picture("raytrace", "--replay '" + recorded + "'"), picture("raytrace", "--frames 6 --input orbit-left"));
  EXPECT_EQ(picture("raytrace", "--panel --replay '" + recorded + "'"),
            picture("raytrace", "--panel --frames 6 --input orbit-left"));
}

// A value the panel set is replayed as it was set, wherever the replayed click lands at this size
// (here: outside the panel, where it changes nothing but the panel's focus).
TEST_F(Recording, APanelValueIsReplayedExactlyWithThePanel) {
  const std::string recorded = at("slider.replay"), clicks = at("clicks.replay");
  const std::string click = "1 panel move 60,200\n1 panel press 60,200\n2 panel release 60,200\n";
  write_whole_file(recorded, click + "2 set camera.azimuth=37.25 panel\n4 end\n");
  write_whole_file(clicks, click + "4 end\n");
  EXPECT_EQ(picture("raytrace", "--panel --replay '" + recorded + "'"),
            picture("raytrace", "--panel --replay '" + clicks + "' --set camera.azimuth=37.25"));
  EXPECT_EQ(picture("raytrace", "--replay '" + recorded + "'"), picture("raytrace", "--set camera.azimuth=37.25"));
}

// Rotations' right-click menu draws in the lab's panel: its +X is kept when replayed with --panel.
TEST_F(Recording, AContextMenuChoiceIsKeptWithThePanel) {
  const std::string recorded = at("menu.replay");
  write_whole_file(recorded, "2 action +X panel\n3 end\n");
  EXPECT_EQ(picture("rotations", "--panel --replay '" + recorded + "'"),
            picture("rotations", "--panel --frames 4 --input +X"));
  EXPECT_NE(picture("rotations", "--panel --replay '" + recorded + "'"), picture("rotations", "--panel --frames 4"));
}

// Without --frames a replay runs through its last frame: its end line, else its last event.
TEST_F(Recording, AReplayWithoutFramesRunsThroughItsLastFrame) {
  const std::string cut = at("cut.replay"), ended = at("ended.replay");
  write_whole_file(cut, "45 action orbit-left\n");
  write_whole_file(ended, "45 action orbit-left\n60 end\n");
  const std::string left = picture("raytrace", "--input orbit-left");
  EXPECT_EQ(picture("raytrace", "--replay '" + cut + "'"), left);
  EXPECT_EQ(picture("raytrace", "--replay '" + ended + "'"), left);
  // The particles animate: 61 frames, not 46.
  write_whole_file(ended, "10 action pause\n11 action pause\n60 end\n");
  EXPECT_EQ(picture("particles", "--set count=500 --replay '" + ended + "'"),
            picture("particles", "--set count=500 --frames 61 --replay '" + ended + "'"));
  EXPECT_NE(picture("particles", "--set count=500 --replay '" + ended + "'"),
            picture("particles", "--set count=500 --frames 46 --replay '" + ended + "'"));
}

// --record may not name the replay (it would be truncated before it is read), the picture or any
// other output of the run: a usage error, and the file untouched.
TEST_F(Recording, RecordMayNameNoOtherFileOfTheRun) {
  const std::string replay = at("session.replay"), png = at("out.png");
  write_whole_file(replay, "0 action orbit-left\n");
  for (const std::string& options :
       {"--replay '" + replay + "' --record '" + replay + "' -o '" + png + "'",
        "--replay '" + replay + "' --record '" + folder_.path().string() + "/./session.replay' -o '" + png + "'",
        "--record '" + png + "' -o '" + png + "'",
        "--panel --panel-items '" + at("items.txt") + "' --record '" + at("items.txt") + "' -o '" + png + "'"}) {
    SCOPED_TRACE(options);
    const auto r = cglab("shot raytrace --size 32x24 " + options);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("--record"), std::string::npos) << r.err;
    EXPECT_EQ(read_whole_file(replay), "0 action orbit-left\n");
    EXPECT_FALSE(std::filesystem::exists(png));
  }
}

}  // namespace
}  // namespace cglab
