// See scene_catalog.h.
#include "spd/scene_catalog.h"

#include <algorithm>
#include <set>

namespace cglab::spd {

namespace fs = std::filesystem;

std::vector<SceneEntry> scene_catalog(const std::vector<fs::path>& scene_dirs) {
  std::vector<SceneEntry> entries;
  std::set<fs::path> seen_files;
  std::set<std::string> seen_names;
  for (const auto& dir : scene_dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& item : fs::directory_iterator(dir, ec)) {
      const auto ext = item.path().extension();
      if ((ext == ".scene" || ext == ".nff") && item.is_regular_file(ec)) here.push_back(item.path());
    }
    std::sort(here.begin(), here.end());
    for (const auto& f : here) {
      const fs::path canonical = fs::weakly_canonical(f, ec);
      const std::string name = f.filename().string();
      if (!seen_files.insert(canonical).second || !seen_names.insert(name).second) continue;
      entries.push_back({name, canonical, nullptr});
    }
  }
  for (const Generator& g : generators()) {
    const std::string name = std::string(g.name) + ".nff";
    if (seen_names.insert(name).second) entries.push_back({name, {}, &g});
  }
  return entries;
}

}  // namespace cglab::spd
