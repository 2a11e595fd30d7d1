// Panel buttons pressed headlessly: `cglab shot --panel --panel-items` says where
// the panel drew each button, a replay presses and releases the mouse there ("FRAME panel press
// X,Y"), and the run's --record shows what each click did. Every button of every lab, its groups
// opened first by clicking them too. Independent of the panel code: the expected actions are the
// lab's declared ones (--list-actions), and a raster picture made by clicks equals the one made
// by the recorded changes replayed without any panel.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/image.h"
#include "support/run_command.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;

struct Item {
  std::string id;
  std::string position;  // "X,Y"
};

class PanelClicks : public ::testing::TestWithParam<const char*> {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("cglab-clicks-" + std::to_string(::getpid()) + "-" + GetParam());
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  cglab::testing::CommandResult shot(const std::string& arguments) {
    auto r = cglab::testing::run_cglab(std::string("shot ") + GetParam() + " " + arguments, at("run"));
    EXPECT_EQ(r.status, 0) << arguments << "\n" << r.err;
    return r;
  }
  std::vector<Item> items(const std::string& path) {
    std::vector<Item> found;
    std::istringstream lines(cglab::testing::read_whole_file(path));
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] == '#') continue;
      const auto space = line.rfind(' ');
      found.push_back({line.substr(0, space), line.substr(space + 1)});
    }
    return found;
  }
  // Clicks each item, two frames a click (press, release), from frame `first`.
  static std::string clicks(const std::vector<Item>& items, long long first) {
    std::string replay;
    for (const Item& item : items) {
      replay += std::to_string(first) + " panel press " + item.position + "\n";
      replay += std::to_string(first + 1) + " panel release " + item.position + "\n";
      first += 2;
    }
    return replay;
  }
  std::vector<std::string> recorded(const std::string& path) {
    std::vector<std::string> events;
    std::istringstream lines(cglab::testing::read_whole_file(path));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] != '#') events.push_back(line.substr(line.find(' ') + 1));
    return events;
  }
};

constexpr const char* kSize = "--size 900x2400";

TEST_P(PanelClicks, EveryPanelButtonActsWhenClickedHeadlessly) {
  const std::string lab = GetParam();
  shot(std::string(kSize) + " --panel --panel-items " + at("items1") + " -o " + at("a.png"));
  std::vector<Item> trees;
  for (const Item& item : items(at("items1")))
    if (item.id.rfind("tree:", 0) == 0)
      trees.insert(trees.begin(), item);  // the last first: opening one moves those below
  const std::string open_trees = clicks(trees, 1);
  cglab::testing::write_whole_file(at("trees.replay"), open_trees);
  const long long after_trees = 1 + 2 * static_cast<long long>(trees.size());
  shot(std::string(kSize) + " --panel --frames " + std::to_string(after_trees + 1) + " --replay " + at("trees.replay") +
       " --panel-items " + at("items2") + " -o " + at("b.png"));

  // Every action button of the opened panel, each clicked once.
  const auto declared = cglab::testing::run_cglab("shot " + lab + " --list-actions", at("run")).out;
  std::set<std::string> actions;
  std::istringstream names(declared);
  for (std::string name; std::getline(names, name);) actions.insert(name);
  std::vector<Item> buttons;
  std::set<std::string> dialog_buttons;  // "file:" items: each opens a modal file chooser
  for (const Item& item : items(at("items2"))) {
    if (actions.count(item.id)) buttons.push_back(item);
    if (item.id.rfind("file:", 0) == 0) dialog_buttons.insert(item.position);
  }
  // A button that opens a file chooser (the ray-tracing lab's Open scene…, whose key is an action)
  // is clicked last: its modal dialog takes every click after it.
  std::stable_partition(buttons.begin(), buttons.end(),
                        [&](const Item& b) { return !dialog_buttons.count(b.position); });
  // Every declared action without an argument has a button (argument actions are the mouse's and
  // the file chooser's).
  std::set<std::string> with_buttons;
  for (const Item& b : buttons) with_buttons.insert(b.id);
  for (const std::string& name : actions)
    if (name.find(':') == std::string::npos) {
      EXPECT_TRUE(with_buttons.count(name)) << "no button for " << name;
    }

  cglab::testing::write_whole_file(at("all.replay"), open_trees + clicks(buttons, after_trees));
  const long long frames = after_trees + 2 * static_cast<long long>(buttons.size()) + 1;
  shot(std::string(kSize) + " --panel --frames " + std::to_string(frames) + " --replay " + at("all.replay") +
       " --record " + at("rec") + " -o " + at("c.png"));
  std::vector<std::string> expected, acted;
  for (const Item& b : buttons) expected.push_back("action " + b.id + " panel");
  for (const std::string& e : recorded(at("rec")))
    if (e.rfind("action ", 0) == 0) acted.push_back(e);
  EXPECT_EQ(acted, expected);

  // Every boolean parameter's checkbox, each clicked once, turns it to the other value.
  std::map<std::string, std::string> booleans;  // KEY -> its value now
  std::istringstream parameters(cglab::testing::run_cglab("shot " + lab + " --list-parameters", at("run")).out);
  for (std::string line; std::getline(parameters, line);) {
    const std::string setting = line.substr(0, line.find('\t'));
    const auto equals = setting.find('=');
    const std::string value = setting.substr(equals + 1);
    if (value == "true" || value == "false") booleans[setting.substr(0, equals)] = value;
  }
  std::vector<Item> boxes;
  for (const Item& item : items(at("items2")))
    if (item.id.rfind("set:", 0) == 0 && booleans.count(item.id.substr(4))) boxes.push_back(item);
  EXPECT_EQ(boxes.size(), booleans.size()) << "a checkbox for every boolean parameter";
  cglab::testing::write_whole_file(at("boxes.replay"), open_trees + clicks(boxes, after_trees));
  shot(std::string(kSize) + " --panel --frames " + std::to_string(after_trees + 2 * boxes.size() + 1) + " --replay " +
       at("boxes.replay") + " --record " + at("rec2") + " -o " + at("d.png"));
  std::vector<std::string> toggled, wanted;
  for (const Item& b : boxes)
    wanted.push_back("set " + b.id.substr(4) + "=" + (booleans[b.id.substr(4)] == "true" ? "false" : "true") +
                     " panel");
  for (const std::string& e : recorded(at("rec2")))
    if (e.rfind("set ", 0) == 0) toggled.push_back(e);
  EXPECT_EQ(toggled, wanted);
}

INSTANTIATE_TEST_SUITE_P(Labs, PanelClicks,
                         ::testing::Values("raster", "rotations", "flight", "raytrace", "particles", "homework"));

// Clicks on the panel replayed with a panel act, and what they changed is recorded; that recording
// replays without a panel to the same view.
TEST(PanelClicksReplay, ClicksAndTheirRecordedChangesMakeTheSamePicture) {
  const fs::path dir = fs::temp_directory_path() / ("cglab-clicks-replay-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto path = [&](const std::string& name) { return (dir / name).string(); };
  ASSERT_EQ(
      cglab::testing::run_cglab(
          "shot raster --size 800x700 --panel --panel-items " + path("items") + " -o " + path("a.png"), path("run"))
          .status,
      0);
  std::string random_at;
  std::istringstream lines(cglab::testing::read_whole_file(path("items")));
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("random ", 0) == 0) random_at = line.substr(7);
  ASSERT_FALSE(random_at.empty()) << "no 'random' button listed";
  cglab::testing::write_whole_file(
      path("clicks"), "1 panel press " + random_at + "\n2 panel release " + random_at + "\n4 panel press " + random_at +
                          "\n5 panel release " + random_at +
                          "\n6 panel move 798,698\n");  // off the button: its tooltip would cover the view
  const auto clicked =
      cglab::testing::run_cglab("shot raster --size 800x700 --panel --frames 7 --replay " + path("clicks") +
                                    " --record " + path("rec") + " -o " + path("clicked.png"),
                                path("run"));
  ASSERT_EQ(clicked.status, 0) << clicked.err;
  const std::string rec = cglab::testing::read_whole_file(path("rec"));
  // Clicked in frame 2's panel, after that frame's draw: it acts from frame 3 on, where it is recorded.
  EXPECT_NE(rec.find("3 action random panel\n"), std::string::npos) << rec;
  // The view beside the panel: 800 - 360 = 440 wide. The recording replayed there without a panel.
  const auto replayed = cglab::testing::run_cglab(
      "shot raster --size 440x700 --frames 7 --replay " + path("rec") + " -o " + path("replayed.png"), path("run"));
  ASSERT_EQ(replayed.status, 0) << replayed.err;
  const auto untouched =
      cglab::testing::run_cglab("shot raster --size 440x700 --frames 7 -o " + path("untouched.png"), path("run"));
  const Image with_panel = read_image(path("clicked.png")), without = read_image(path("replayed.png")),
              none = read_image(path("untouched.png"));
  int differing = 0, changed = 0;
  for (int y = 0; y < 700; ++y)
    for (int x = 0; x < 440; ++x) {
      differing += !std::equal(with_panel.at(x, y), with_panel.at(x, y) + 3, without.at(x, y));
      changed += !std::equal(none.at(x, y), none.at(x, y) + 3, without.at(x, y));
    }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(changed, 100) << "two random triangles drew nothing";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cglab
