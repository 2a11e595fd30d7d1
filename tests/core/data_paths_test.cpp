// core/data_paths: the search rule for shipped data and the SPD cache, driven through
// resolve_data_paths with hand-made inputs; the expected orders are written out from the rule's
// description in data_paths.h, not computed.
#include "core/data_paths.h"

#include <gtest/gtest.h>

namespace cglab {
namespace {

namespace fs = std::filesystem;

DataPathInputs typical() {
  DataPathInputs in;
  in.executable = "/opt/cglab/bin/cglab";
  in.install_data_dir = "/usr/local/share/cglab";
  in.source_dir = "/src/cglab";
  in.home = "/home/student";
  in.user_id = "1000";
  return in;
}

TEST(DataPaths, ShippedDataBesideTheExecutableThenPrefixThenSource) {
  const DataPaths p = resolve_data_paths(typical());
  const std::vector<fs::path> scenes = {"/opt/cglab/share/cglab/scenes", "/usr/local/share/cglab/scenes",
                                        "/src/cglab/scenes"};
  const std::vector<fs::path> assets = {"/opt/cglab/share/cglab/assets", "/usr/local/share/cglab/assets",
                                        "/src/cglab/assets"};
  EXPECT_EQ(p.scene_dirs, scenes);
  EXPECT_EQ(p.asset_roots, assets);
}

TEST(DataPaths, UserSceneFoldersComeFirstOptionsBeforeEnvironment) {
  DataPathInputs in = typical();
  in.extra_scene_dirs = {"/work/mine", "rel/dir"};
  in.scenes_env = "/a::/b:";  // empty entries are skipped
  const DataPaths p = resolve_data_paths(in);
  ASSERT_GE(p.scene_dirs.size(), 4u);
  EXPECT_EQ(p.scene_dirs[0], fs::path("/work/mine"));
  EXPECT_EQ(p.scene_dirs[1], fs::path("rel/dir"));
  EXPECT_EQ(p.scene_dirs[2], fs::path("/a"));
  EXPECT_EQ(p.scene_dirs[3], fs::path("/b"));
  EXPECT_EQ(p.scene_dirs.size(), 7u);
}

TEST(DataPaths, AssetsEnvironmentFirstAndNoFolderTwice) {
  DataPathInputs in = typical();
  in.assets_env = "/src/cglab/assets/";                   // the same folder as the source tree's, spelled differently
  in.install_data_dir = "/opt/cglab/bin/../share/cglab";  // the same as beside the executable
  const DataPaths p = resolve_data_paths(in);
  const std::vector<fs::path> assets = {"/src/cglab/assets", "/opt/cglab/share/cglab/assets"};
  EXPECT_EQ(p.asset_roots, assets);
}

TEST(DataPaths, NoExecutableOrSourceStillHasThePrefix) {
  DataPathInputs in;
  in.install_data_dir = "/usr/share/cglab";
  in.home = "/root";
  const DataPaths p = resolve_data_paths(in);
  EXPECT_EQ(p.scene_dirs, std::vector<fs::path>{"/usr/share/cglab/scenes"});
}

TEST(DataPaths, CacheFollowsXdgThenHomeThenTemp) {
  DataPathInputs in = typical();
  in.xdg_cache_home = "/xdg";
  EXPECT_EQ(resolve_data_paths(in).spd_cache_dir.parent_path(), fs::path("/xdg/cglab"));
  in.xdg_cache_home = "relative/cache";  // the XDG spec says to ignore a relative path
  EXPECT_EQ(resolve_data_paths(in).spd_cache_dir.parent_path(), fs::path("/home/student/.cache/cglab"));
  in.xdg_cache_home.clear();
  in.home.clear();
  EXPECT_EQ(resolve_data_paths(in).spd_cache_dir.parent_path(), fs::temp_directory_path() / "cglab-1000");
  // Versioned, so a newer cglab never reads scenes an older generator wrote.
  EXPECT_EQ(resolve_data_paths(in).spd_cache_dir.filename().string().rfind("spd-", 0), 0u);
}

TEST(DataPaths, FindAssetNamesEveryFolderLookedIn) {
  DataPaths p;
  p.asset_roots = {"/nonexistent/one", "/nonexistent/two"};
  set_data_paths(p);
  EXPECT_FALSE(locate_asset("textures/ground.png"));
  try {
    find_asset("textures/ground.png");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("/nonexistent/one"), std::string::npos) << message;
    EXPECT_NE(message.find("/nonexistent/two"), std::string::npos) << message;
  }
  p.asset_roots = {"/nonexistent/one", CGLAB_SOURCE_DIR "/assets"};
  set_data_paths(p);
  EXPECT_EQ(find_asset("textures/ground.png"), fs::path(CGLAB_SOURCE_DIR "/assets/textures/ground.png"));
}

}  // namespace
}  // namespace cglab
