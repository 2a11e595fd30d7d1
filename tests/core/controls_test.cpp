// Parameters and actions: one declaration drives --set, --input and the recorder.
#include "core/controls.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/data_paths.h"
#include "core/error.h"

namespace cglab {
namespace {

struct Fixture : ::testing::Test {
  double dt = 0.01;
  int count = 100;
  bool paused = false;
  Vec3d wind{0, 0, 0};
  Vec3f tint{1, 0, 0};
  int mode = 0;
  std::vector<std::string> log;
  Controls c;
  void SetUp() override {
    c.number("dt", &dt, 1e-4, 1.0, "time step");
    c.integer("count", &count, 1, 1000, "particles");
    c.boolean("paused", &paused, "pause");
    c.vector3("wind", &wind, -10, 10, "wind velocity");
    c.color("tint", &tint, "color");
    c.choice("mode", &mode, {"lines", "points"}, "drawing");
    c.action("step", "s", "single step", [this] { log.push_back("step"); });
    c.action_with_argument("click", "X,Y", "a click",
                           [this](std::string_view a) { log.push_back("click " + std::string(a)); });
  }
};

TEST_F(Fixture, SetParsesEveryKind) {
  c.set("dt=0.5");
  c.set("count=7");
  c.set("paused=on");
  c.set("wind=1,-2.5,3e-1");
  c.set("tint=0,0.5,1");
  c.set("mode=points");
  EXPECT_DOUBLE_EQ(dt, 0.5);
  EXPECT_EQ(count, 7);
  EXPECT_TRUE(paused);
  EXPECT_EQ(wind, Vec3d(1, -2.5, 0.3));
  EXPECT_FLOAT_EQ(tint.y, 0.5f);
  EXPECT_EQ(mode, 1);
  c.set("mode=0");
  EXPECT_EQ(mode, 0);
}

TEST_F(Fixture, SetRefusesBadValuesWithoutChangingThem) {
  EXPECT_THROW(c.set("dt=2"), Error);  // out of range
  EXPECT_THROW(c.set("dt=nan"), Error);
  EXPECT_THROW(c.set("dt=1e999"), Error);
  EXPECT_THROW(c.set("count=1.5"), Error);
  EXPECT_THROW(c.set("wind=1,2"), Error);
  EXPECT_THROW(c.set("paused=maybe"), Error);
  EXPECT_THROW(c.set("mode=spheres"), Error);
  EXPECT_THROW(c.set("nosuch=1"), Error);
  EXPECT_THROW(c.set("dt"), Error);
  EXPECT_DOUBLE_EQ(dt, 0.01);
  EXPECT_EQ(count, 100);
}

TEST_F(Fixture, ResetRestoresDeclaredDefaults) {
  c.set("dt=0.5");
  c.set("wind=1,1,1");
  c.reset_parameters();
  EXPECT_DOUBLE_EQ(dt, 0.01);
  EXPECT_EQ(wind, Vec3d(0, 0, 0));
}

TEST_F(Fixture, InvokeRunsActionsInOrderAndChecksArguments) {
  c.invoke_all("step click:3,4  step");
  EXPECT_EQ(log, (std::vector<std::string>{"step", "click 3,4", "step"}));
  EXPECT_THROW(c.invoke("click"), Error);
  EXPECT_THROW(c.invoke("step:1"), Error);
  EXPECT_THROW(c.invoke("jump"), Error);
  EXPECT_EQ(c.find_action_by_key("s")->name, "step");
}

TEST_F(Fixture, ObserverSeesReplayableEvents) {
  std::vector<std::string> events;
  c.set_observer([&](const std::string& e) { events.push_back(e); });
  c.set("dt=0.25");
  c.invoke("click:1,2");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0], "set dt=0.25");
  EXPECT_EQ(events[1], "action click:1,2");
  // Replaying the recorded events on a fresh declaration reproduces the state.
  dt = 0.01;
  log.clear();
  c.set_observer(nullptr);
  c.set(events[0].substr(4));
  c.invoke(events[1].substr(7));
  EXPECT_DOUBLE_EQ(dt, 0.25);
  EXPECT_EQ(log, std::vector<std::string>{"click 1,2"});
}

TEST(ControlsDeclaration, DuplicateNamesAreRefused) {
  Controls c;
  double a = 0;
  c.number("a", &a, 0, 1, "");
  EXPECT_THROW(c.number("a", &a, 0, 1, ""), Error);
  c.action("go", "", "", [] {});
  EXPECT_THROW(c.action("go", "", "", [] {}), Error);
}

TEST(FormatNumber, SeventeenDigitsRoundTrip) {
  const double values[] = {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0};
  for (double v : values) EXPECT_EQ(std::stod(format_number(v)), v);
  EXPECT_EQ(format_number(0.1), "0.10000000000000001");
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// The panel's labels, read by people: separators become spaces, the sign of a +/- pair goes.
TEST(ReadableName, SpellsKeysAndActionsAsWords) {
  EXPECT_EQ(readable_name("camera.azimuth+"), "Camera azimuth");
  EXPECT_EQ(readable_name("camera.azimuth-"), "Camera azimuth");
  EXPECT_EQ(readable_name("start_radius"), "Start radius");
  EXPECT_EQ(readable_name("+X"), "X");
  EXPECT_EQ(readable_name("next-scene"), "Next scene");
  EXPECT_EQ(readable_name("heli0.tail_rotor+"), "Heli0 tail rotor");
  EXPECT_EQ(readable_name("+"), "+");  // nothing left: the name itself
}

// A save through Controls never reaches cglab's shipped data, whoever invokes it.
TEST(ControlsFiles, SavingIntoShippedDataIsRefusedBeforeTheActionRuns) {
  Controls controls;
  bool ran = false;
  controls.action_with_argument("thing.save", "PATH", "save", [&](std::string_view) { ran = true; })
      .writes_file()
      .file_chooser({".txt"});
  const DataPaths& paths = data_paths();
  ASSERT_FALSE(paths.asset_roots.empty());
  const std::string shipped = (paths.asset_roots.front() / "curves" / "x.txt").string();
  if (!std::filesystem::exists(paths.asset_roots.front())) GTEST_SKIP() << "no shipped assets folder here";
  EXPECT_THROW(controls.invoke("thing.save:" + shipped), Error);
  EXPECT_FALSE(ran);
  controls.invoke("thing.save:" + (std::filesystem::temp_directory_path() / "mine.txt").string());
  EXPECT_TRUE(ran);
  EXPECT_EQ(controls.find_action("thing.save")->extensions, std::vector<std::string>{".txt"});
}

}  // namespace
}  // namespace cglab

namespace cglab {
namespace {

// A key for a file dialog: the chooser action takes no argument, runs nothing of the lab, and
// leaves one request for the panel; it must name a file action with a chooser.
TEST(ControlsFiles, ChooserActionAsksForItsFileActionsChooserOnce) {
  Controls controls;
  std::string opened;
  controls.action_with_argument("thing.open", "PATH", "read a thing", [&](std::string_view p) { opened = p; })
      .reads_file()
      .file_chooser({".thing"})
      .labelled("Open thing...");
  const Action& key = controls.chooser("choose-thing", "o", "thing.open");
  EXPECT_EQ(key.key, "o");
  EXPECT_TRUE(key.argument.empty());
  EXPECT_EQ(key.label, "Open thing...");
  EXPECT_EQ(key.help, "Open thing... (a file chooser; the file chosen runs thing.open:PATH)");
  EXPECT_EQ(controls.find_chooser_of("thing.open"), controls.find_action("choose-thing"));
  EXPECT_EQ(controls.find_chooser_of("choose-thing"), nullptr);
  std::vector<std::string> events;
  controls.set_observer([&](const std::string& e) { events.push_back(e); });
  EXPECT_EQ(controls.take_chooser_request(), "");
  controls.invoke(controls.find_action_by_key("o")->name);
  EXPECT_EQ(controls.take_chooser_request(), "thing.open");
  EXPECT_EQ(controls.take_chooser_request(), "");
  EXPECT_TRUE(opened.empty());
  EXPECT_EQ(events, std::vector<std::string>{"action choose-thing"});  // recorded like any key
  controls.action("plain", "p", "no file", [] {});
  EXPECT_THROW(controls.chooser("choose-plain", "q", "plain"), Error);
  EXPECT_THROW(controls.chooser("choose-none", "q", "missing"), Error);
}

// A choice whose list grows (the ray-tracing lab's scenes after Open scene…): --set takes the new
// option by name, the value keeps its index.
TEST(ControlsChoice, OptionsCanGrowAndKeepTheChoice) {
  Controls controls;
  int index = 1;
  controls.choice("scene", &index, {"a", "b"}, "scene");
  controls.set_choice_options("scene", {"a", "b", "c"});
  EXPECT_EQ(controls.find_parameter("scene")->value(), "b");
  controls.set("scene=c");
  EXPECT_EQ(index, 2);
  EXPECT_THROW(controls.set_choice_options("nope", {"x"}), Error);
  EXPECT_THROW(controls.set_choice_options("scene", {}), Error);
}

TEST(FormatShortNumber, ShortWhereNineDigitsGiveItBack) {
  EXPECT_EQ(format_short_number(0.6), "0.6");
  EXPECT_EQ(format_short_number(0.1 + 0.2), "0.30000000000000004");
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0, 0.8}) EXPECT_EQ(std::stod(format_short_number(v)), v);
}

}  // namespace
}  // namespace cglab
