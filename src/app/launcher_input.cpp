// See launcher_input.h.
#include "app/launcher_input.h"

#include <algorithm>

namespace cglab {

LauncherAction launcher_action(std::string_view key, std::size_t lab_count, std::size_t selected) {
  using Kind = LauncherAction::Kind;
  if (key == "Escape") return {Kind::Quit, 0};
  if (lab_count == 0) return {};
  selected = std::min(selected, lab_count - 1);
  if (key.size() == 1 && key[0] >= '1' && key[0] <= '9') {
    const auto lab = static_cast<std::size_t>(key[0] - '1');
    return lab < lab_count ? LauncherAction{Kind::Open, lab} : LauncherAction{};
  }
  if (key == "Down") return {Kind::Select, (selected + 1) % lab_count};
  if (key == "Up") return {Kind::Select, (selected + lab_count - 1) % lab_count};
  if (key == "Enter") return {Kind::Open, selected};
  return {};
}

std::string launcher_number_keys(std::size_t lab_count) {
  const std::size_t last = std::clamp<std::size_t>(lab_count, 1, 9);
  return last == 1 ? "1" : "1-" + std::to_string(last);
}

}  // namespace cglab
