// Where cglab finds what it ships (assets/: textures and curves; scenes/: ray-casting scenes) and
// where it caches what it generates (the SPD scenes): a bare clone, a build tree, an
// installed prefix and a copied binary all find their data, and a user can add scene folders.
//
// One rule serves the build tree and the installed tree alike: data lives in
// <executable's folder>/../share/cglab/ (the build creates build/share/cglab/{assets,scenes} as
// links to the source tree; `cmake --install` copies them to PREFIX/share/cglab/). A binary copied
// elsewhere falls back to the install prefix and then the source tree it was built from.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cglab {

// Everything the search depends on, gathered by the app (environment, executable path, options),
// so the rule itself is a pure function that tests can drive.
struct DataPathInputs {
  std::vector<std::filesystem::path> extra_scene_dirs;  // --scenes DIR (each), searched first
  std::string scenes_env;                               // $CGLAB_SCENES: folders separated by ':'
  std::string assets_env;                               // $CGLAB_ASSETS: one folder
  std::filesystem::path executable;                     // /proc/self/exe (empty if unknown)
  std::filesystem::path install_data_dir;               // PREFIX/share/cglab compiled in (may be empty)
  std::filesystem::path source_dir;                     // the source tree compiled in (may be empty)
  std::string xdg_cache_home, home;                     // $XDG_CACHE_HOME, $HOME
  std::string user_id;                                  // for the fallback cache under the temp folder
};

struct DataPaths {
  std::vector<std::filesystem::path> scene_dirs;   // in search order, existing or not
  std::vector<std::filesystem::path> asset_roots;  // in search order, existing or not
  std::filesystem::path spd_cache_dir;             // generated SPD scenes (created on first use)
  // The first level of spd_cache_dir that is cglab's own ($XDG_CACHE_HOME/cglab, ~/.cache/cglab or
  // $TMPDIR/cglab-UID): from there down, the cache's folders are private (core/private_folder.h).
  std::filesystem::path spd_cache_root;
};

DataPaths resolve_data_paths(const DataPathInputs& inputs);

// The inputs of this process: the environment, /proc/self/exe and the compiled-in folders.
DataPathInputs process_data_path_inputs();

// The process-wide paths: resolved from process_data_path_inputs() on first use unless the app set
// them (main sets them once, after reading --scenes).
const DataPaths& data_paths();
void set_data_paths(DataPaths paths);

// The first of `paths`' asset roots holding `relative`, or nullopt. The one asset finder: the
// overloads without `paths` use the process-wide paths, LabContext its own.
std::optional<std::filesystem::path> locate_asset(const DataPaths& paths, const std::string& relative);
std::filesystem::path find_asset(const DataPaths& paths, const std::string& relative);
// The first asset root holding `relative`, or nullopt.
std::optional<std::filesystem::path> locate_asset(const std::string& relative);
// The first asset root holding `relative` (e.g. "textures/ground.png"); throws cglab::Error naming
// every folder looked in when none does.
std::filesystem::path find_asset(const std::string& relative);

}  // namespace cglab
