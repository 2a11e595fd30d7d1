// Where SPD's own generated files are (../shared/scenes/spd beside the repository), for the tests
// that compare with them. A clone has no ../shared: those tests GTEST_SKIP() with this reason.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace cglab::testing {

inline constexpr const char* kNoSpdReference =
    "../shared/scenes/spd (SPD's own files) is not beside this checkout; the comparison with them is skipped";

// The path of SPD's own NAME.nff, or nullopt when it is not there.
inline std::optional<std::string> spd_reference_file(const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::path(CGLAB_SOURCE_DIR) / ".." / "shared" / "scenes" / "spd" / (name + ".nff");
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  return path.string();
}

}  // namespace cglab::testing
