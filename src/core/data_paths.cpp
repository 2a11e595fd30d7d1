// See data_paths.h: the search rule for shipped data and the SPD scene cache.
#include "core/data_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <mutex>

#include "core/error.h"
#include "core/user_folders.h"

#ifndef CGLAB_INSTALL_DATA_DIR
#define CGLAB_INSTALL_DATA_DIR ""
#endif
#ifndef CGLAB_DATA_SOURCE_DIR
#define CGLAB_DATA_SOURCE_DIR ""
#endif
#ifndef CGLAB_VERSION
#define CGLAB_VERSION "dev"
#endif

namespace cglab {

namespace fs = std::filesystem;

namespace {

void add_unique(std::vector<fs::path>& list, const fs::path& path) {
  if (path.empty()) return;
  fs::path normal = path.lexically_normal();
  if (!normal.has_filename() && normal.has_relative_path()) normal = normal.parent_path();  // "a/b/" is "a/b"
  for (const auto& p : list)
    if (p == normal) return;
  list.push_back(normal);
}

// The data roots in search order: beside the executable, the install prefix, the source tree.
std::vector<fs::path> data_roots(const DataPathInputs& in) {
  std::vector<fs::path> roots;
  if (!in.executable.empty()) add_unique(roots, in.executable.parent_path() / ".." / "share" / "cglab");
  add_unique(roots, in.install_data_dir);
  add_unique(roots, in.source_dir);
  return roots;
}

std::string env_or_empty(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::string(value) : std::string();
}

std::mutex g_mutex;
std::optional<DataPaths> g_paths;

}  // namespace

DataPaths resolve_data_paths(const DataPathInputs& in) {
  DataPaths out;
  for (const auto& dir : in.extra_scene_dirs) add_unique(out.scene_dirs, dir);
  std::size_t start = 0;
  while (start <= in.scenes_env.size()) {
    const std::size_t end = std::min(in.scenes_env.find(':', start), in.scenes_env.size());
    if (end > start) add_unique(out.scene_dirs, in.scenes_env.substr(start, end - start));
    start = end + 1;
  }
  if (!in.assets_env.empty()) add_unique(out.asset_roots, in.assets_env);
  for (const auto& root : data_roots(in)) {
    add_unique(out.scene_dirs, root / "scenes");
    add_unique(out.asset_roots, root / "assets");
  }
  // The cache is versioned: a newer cglab whose generators changed never reads an older file.
  const std::string leaf = std::string("spd-") + CGLAB_VERSION;
  if (!in.xdg_cache_home.empty() && fs::path(in.xdg_cache_home).is_absolute())
    out.spd_cache_root = fs::path(in.xdg_cache_home) / "cglab";
  else if (!in.home.empty())
    out.spd_cache_root = fs::path(in.home) / ".cache" / "cglab";
  else
    out.spd_cache_root = fs::temp_directory_path() / ("cglab-" + in.user_id);
  out.spd_cache_dir = out.spd_cache_root / leaf;
  return out;
}

DataPathInputs process_data_path_inputs() {
  DataPathInputs in;
  in.scenes_env = env_or_empty("CGLAB_SCENES");
  in.assets_env = env_or_empty("CGLAB_ASSETS");
  std::error_code ec;
  in.executable = fs::read_symlink("/proc/self/exe", ec);
  if (ec) in.executable.clear();
  in.install_data_dir = CGLAB_INSTALL_DATA_DIR;
  in.source_dir = CGLAB_DATA_SOURCE_DIR;
  in.xdg_cache_home = env_or_empty("XDG_CACHE_HOME");
  in.home = home_folder();
  in.user_id = std::to_string(static_cast<unsigned long>(getuid()));
  return in;
}

const DataPaths& data_paths() {
  std::lock_guard lock(g_mutex);
  if (!g_paths) g_paths = resolve_data_paths(process_data_path_inputs());
  return *g_paths;
}

void set_data_paths(DataPaths paths) {
  std::lock_guard lock(g_mutex);
  g_paths = std::move(paths);
}

std::optional<fs::path> locate_asset(const std::string& relative) { return locate_asset(data_paths(), relative); }

fs::path find_asset(const std::string& relative) { return find_asset(data_paths(), relative); }

std::optional<fs::path> locate_asset(const DataPaths& paths, const std::string& relative) {
  for (const auto& root : paths.asset_roots) {
    std::error_code ec;
    if (fs::is_regular_file(root / relative, ec)) return root / relative;
  }
  return std::nullopt;
}

fs::path find_asset(const DataPaths& paths, const std::string& relative) {
  if (auto found = locate_asset(paths, relative)) return *found;
  std::string looked;
  for (const auto& root : paths.asset_roots) looked += (looked.empty() ? "" : ", ") + root.string();
  throw Error("cannot find assets/" + relative + " (looked in " + looked + "; set CGLAB_ASSETS to the assets folder)");
}

}  // namespace cglab
