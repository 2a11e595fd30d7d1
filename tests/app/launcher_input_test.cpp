// The launcher's keyboard (app/launcher_input.h), the one rule both shells use: for every number of
// labs from 1 to 12, each number key opens its lab or nothing, Up/Down wrap around the list, Enter
// opens the selection, Esc quits, and other keys do nothing — checked key by key against the
// README's description, written out here.
#include <gtest/gtest.h>

#include <string>

#include "app/launcher_input.h"

namespace cglab {
namespace {

using Kind = LauncherAction::Kind;

TEST(LauncherInput, NumberKeysOpenTheirLabForAnyNumberOfLabs) {
  for (std::size_t count = 1; count <= 12; ++count)
    for (char key = '0'; key <= '9'; ++key) {
      SCOPED_TRACE(std::to_string(count) + " labs, key " + key);
      const LauncherAction action = launcher_action(std::string(1, key), count, 0);
      const int number = key - '0';  // the lab's number on the launcher, from 1
      if (number >= 1 && number <= static_cast<int>(count))
        EXPECT_EQ(action, (LauncherAction{Kind::Open, static_cast<std::size_t>(number - 1)}));
      else
        EXPECT_EQ(action.kind, Kind::Nothing);
    }
}

TEST(LauncherInput, SixLabsGiveTheSixthKeySix) {
  EXPECT_EQ(launcher_action("6", 6, 2), (LauncherAction{Kind::Open, 5}));
  EXPECT_EQ(launcher_action("6", 5, 2).kind, Kind::Nothing);
  EXPECT_EQ(launcher_number_keys(6), "1-6");
  EXPECT_EQ(launcher_number_keys(5), "1-5");
  EXPECT_EQ(launcher_number_keys(1), "1");
  EXPECT_EQ(launcher_number_keys(14), "1-9");
}

TEST(LauncherInput, UpAndDownWrapAndEnterOpensTheSelection) {
  for (std::size_t count = 1; count <= 7; ++count)
    for (std::size_t selected = 0; selected < count; ++selected) {
      SCOPED_TRACE(std::to_string(count) + " labs, selected " + std::to_string(selected));
      const std::size_t below = selected + 1 == count ? 0 : selected + 1;
      const std::size_t above = selected == 0 ? count - 1 : selected - 1;
      EXPECT_EQ(launcher_action("Down", count, selected), (LauncherAction{Kind::Select, below}));
      EXPECT_EQ(launcher_action("Up", count, selected), (LauncherAction{Kind::Select, above}));
      EXPECT_EQ(launcher_action("Enter", count, selected), (LauncherAction{Kind::Open, selected}));
    }
}

TEST(LauncherInput, EscQuitsAndOtherKeysDoNothing) {
  EXPECT_EQ(launcher_action("Escape", 6, 3).kind, Kind::Quit);
  EXPECT_EQ(launcher_action("Escape", 0, 0).kind, Kind::Quit);
  for (const char* key : {"x", "Left", "Right", "Space", "Tab", "F3", "11", "", "Return"})
    EXPECT_EQ(launcher_action(key, 6, 1).kind, Kind::Nothing) << key;
  // An empty list or a stale selection never opens a lab that is not there.
  EXPECT_EQ(launcher_action("Enter", 0, 0).kind, Kind::Nothing);
  EXPECT_EQ(launcher_action("1", 0, 0).kind, Kind::Nothing);
  EXPECT_EQ(launcher_action("Enter", 3, 7), (LauncherAction{Kind::Open, 2}));
}

}  // namespace
}  // namespace cglab
