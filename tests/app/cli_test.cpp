// The command line as a user meets it: help, version, one-line errors with exit 2, a window under
// Xvfb when xvfb-run is installed, the no-display gallery, and record/replay files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/error.h"
#include "core/image.h"
#include "support/registered_labs.h"
#include "support/run_command.h"

namespace cglab {
namespace {

struct Result {
  int status;
  std::string output;  // stdout and stderr together
};

Result run(const std::string& arguments, const std::string& prefix = "env -u DISPLAY -u WAYLAND_DISPLAY") {
  const auto r = testing::run_cglab(arguments, ::testing::TempDir() + "app_cli", prefix);
  return {r.status, r.out + r.err};
}

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(AppCli, HelpAndVersion) {
  auto help = run("--help");
  EXPECT_EQ(help.status, 0);
  for (const char* sub : {"gui", "shot", "bench"}) EXPECT_NE(help.output.find(sub), std::string::npos) << sub;
  auto version = run("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.output.rfind("cglab ", 0), 0u);
  EXPECT_EQ(run("shot --help").status, 0);
}

// Every help text that names the labs names every registered one (homework included).
TEST(AppCli, HelpTextsListEveryRegisteredLab) {
  const std::vector<std::string> names = testing::registered_labs(::testing::TempDir() + "app_cli");
  ASSERT_GE(names.size(), 6u);
  for (const char* command : {"shot --help", "gui --help"}) {
    const Result help = run(command);
    EXPECT_EQ(help.status, 0) << command;
    std::istringstream lines(help.output);
    std::string lab_line;
    for (std::string line; std::getline(lines, line);)
      if (line.find("  LAB ") == 0) lab_line = line;
    ASSERT_FALSE(lab_line.empty()) << command << " has no LAB argument line:\n" << help.output;
    for (const auto& name : names) EXPECT_NE(lab_line.find(name), std::string::npos) << command << " omits " << name;
  }
}

// The spec's credits: `cglab --version` names every outside tool and data set cglab uses
// (README, "Credits"), one line each, and the README and main.cpp's header comment carry the same lines.
TEST(AppCli, VersionCreditsEveryToolAndDataSetOneLineEach) {
  const auto version = run("--version");
  ASSERT_EQ(version.status, 0);
  std::vector<std::string> lines;
  std::istringstream in(version.output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("  ", 0) == 0) lines.push_back(line.substr(2));
  for (const char* name : {"GLFW", "Dear ImGui", "stb_image", "Mesa", "GoogleTest", "Google Benchmark", "Embree",
                           "Eric Haines", "Utah teapot", "Textures"}) {
    const auto count = std::count_if(lines.begin(), lines.end(),
                                     [&](const std::string& l) { return l.find(name) != std::string::npos; });
    EXPECT_EQ(count, 1) << name;
  }
  const std::string readme = cglab::testing::read_whole_file(CGLAB_SOURCE_DIR "/README.md");
  const std::string main_cpp = cglab::testing::read_whole_file(CGLAB_SOURCE_DIR "/src/app/main.cpp");
  for (const auto& line : lines) {
    EXPECT_NE(readme.find("\n- " + line + "\n"), std::string::npos) << "README lacks: " << line;
    EXPECT_NE(main_cpp.find("\n// - " + line + "\n"), std::string::npos) << "main.cpp's header lacks: " << line;
  }
}

TEST(AppCli, UnknownThingsAreOneLineUsageErrors) {
  for (const char* bad : {"frobnicate", "--frobnicate", "gui", "shot raster --frobnicate", "shot", "bench nosuch"}) {
    auto r = run(bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_EQ(r.output.rfind("cglab: ", 0), 0u) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  auto lab = run("shot nolab -o /tmp/x.png");
  EXPECT_EQ(lab.status, 2) << lab.output;
}

TEST(AppCli, NoDisplayLauncherRendersAGallery) {
  const std::string dir = temp_dir() + "/gallery";
  auto r = run("--gallery " + dir);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  // One picture per lab, each showing something (not one flat color).
  ASSERT_TRUE(std::filesystem::is_directory(dir));
  std::size_t pictures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
    const Image image = read_image(entry.path().string());
    EXPECT_GT(image.width, 0);
    bool varies = false;
    for (std::size_t i = 0; i < image.pixels.size() && !varies; ++i)
      varies = image.pixels[i] != image.pixels[i % static_cast<std::size_t>(image.channels)];
    EXPECT_TRUE(varies) << entry.path() << " is one flat color";
    ++pictures;
  }
  EXPECT_EQ(pictures, labs().size());
}

TEST(AppCli, WindowRunsUnderXvfb) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string shot = temp_dir() + "/window.png";
  auto r = run("--frames 3 --screenshot " + shot, "xvfb-run -a -s '-screen 0 1024x768x24'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(shot)) << r.output;
}

// A session recorded in the real window replays headlessly to the same picture as applying the
// same inputs directly: recording captures every action, replay applies them at their frames.
TEST(AppReplay, RecordedWindowSessionReplaysToTheSamePicture) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const std::string dir = temp_dir();
  const std::string recording = dir + "/session.replay";
  auto recorded =
      run("gui raster --input 'random random click:5,5 click:70,8 click:30,50' --frames 2 --record " + recording,
          "xvfb-run -a -s '-screen 0 1024x768x24'");
  ASSERT_EQ(recorded.status, 0) << recorded.output;
  const auto events = read_replay(recording);
  ASSERT_EQ(events.size(), 6u);
  EXPECT_EQ(events[2].event, "action click:5,5");
  EXPECT_EQ(events[5].event, "end");  // the session's last frame, 1
  EXPECT_EQ(events[5].frame, 1);
  const std::string replayed = dir + "/replayed.png", direct = dir + "/direct.png";
  ASSERT_EQ(run("shot raster --size 320x240 --replay " + recording + " -o " + replayed).status, 0);
  ASSERT_EQ(
      run("shot raster --size 320x240 --input 'random random click:5,5 click:70,8 click:30,50' -o " + direct).status,
      0);
  const Image a = read_image(replayed), b = read_image(direct);
  EXPECT_EQ(a.pixels, b.pixels);
  const Image empty = [&] {
    EXPECT_EQ(run("shot raster --size 320x240 -o " + dir + "/empty.png").status, 0);
    return read_image(dir + "/empty.png");
  }();
  EXPECT_NE(a.pixels, empty.pixels);  // the replay really drew something
}

TEST(AppReplay, RoundTripAndErrors) {
  const std::string path = temp_dir() + "/session.replay";
  const std::vector<ReplayEvent> events = {{0, "action +X"}, {3, "set dt=0.5"}, {3, "action click:4,5"}};
  write_replay(path, events);
  const auto back = read_replay(path);
  ASSERT_EQ(back.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(back[i].frame, events[i].frame);
    EXPECT_EQ(back[i].event, events[i].event);
  }
  std::ofstream(path) << "# comment\n0 action go\n5 jump high\n";
  try {
    read_replay(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  std::ofstream(path) << "5 action a\n2 action b\n";
  EXPECT_THROW(read_replay(path), InputError);
}

}  // namespace
}  // namespace cglab
