// The launcher's keyboard (README "In the window"), one rule for both shells (app/window_shell.cpp
// and web/web_shell.cpp): 1–9 open the lab of that number, Up/Down move the selection
// (wrapping), Enter opens the selected lab, Esc quits. GL-, GLFW- and ImGui-free, for any number
// of labs, so the registry decides how many keys there are and a test can check every one.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cglab {

struct LauncherAction {
  enum class Kind { Nothing, Open, Select, Quit };
  Kind kind = Kind::Nothing;
  std::size_t lab = 0;  // Open: the lab to open; Select: the newly selected lab (registry indices)
  bool operator==(const LauncherAction&) const = default;
};

// What `key` (gl/window.h's spelling: "1", "Down", "Enter", "Escape") does in a launcher listing
// `lab_count` labs with lab `selected` selected. The page has no window to close: the web shell
// ignores Quit.
LauncherAction launcher_action(std::string_view key, std::size_t lab_count, std::size_t selected);

// The number keys for the launcher's hint: "1-6" for six labs, "1" for one, "1-9" from nine on.
std::string launcher_number_keys(std::size_t lab_count);

}  // namespace cglab
