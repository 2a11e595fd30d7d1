// cglab finds its data wherever it is — after `cmake --install` (PREFIX/bin/cglab with
// PREFIX/share/cglab/{assets,scenes}), and as a binary copied away from any data (it falls back to
// the source tree it was built from). Checked through `cglab paths --json` and real renders.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/json_reader.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using cglab::testing::Json;
using cglab::testing::JsonParser;

int run_shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
}

// A clean environment: no user overrides, and a private cache.
std::string clean_env(const fs::path& home) {
  return "env -u CGLAB_ASSETS -u CGLAB_SCENES -u XDG_CACHE_HOME HOME='" + home.string() + "' ";
}

Json paths_of(const fs::path& binary, const fs::path& home) {
  const fs::path out = home / "paths.json";
  EXPECT_EQ(run_shell(clean_env(home) + "'" + binary.string() + "' paths --json > '" + out.string() + "'"), 0);
  return JsonParser::parse(cglab::testing::read_whole_file(out.string()));
}

std::vector<std::string> scene_names(const Json& paths) {
  std::vector<std::string> names;
  for (const auto& s : paths["scenes"].array) names.push_back(s["name"].string);
  return names;
}

const std::vector<std::string> kListed = {"glass.scene", "mirrors.scene", "part1-ids.scene", "spheres.scene",
                                          "balls.nff",   "gears.nff",     "mount.nff",       "rings.nff",
                                          "teapot.nff",  "tetra.nff",     "tree.nff"};

TEST(Install, InstalledCglabUsesItsOwnShareFolder) {
  const cglab::testing::ScratchFolder tmp("cglab-install");
  const fs::path prefix = tmp.path() / "prefix";
  const fs::path build = fs::path(CGLAB_BINARY).parent_path().parent_path();
  ASSERT_EQ(run_shell("'" CGLAB_CMAKE_COMMAND "' --install '" + build.string() + "' --prefix '" + prefix.string() +
                      "' >/dev/null"),
            0);
  const fs::path installed = prefix / "bin" / "cglab";
  ASSERT_TRUE(fs::is_regular_file(installed));
  EXPECT_TRUE(fs::is_regular_file(prefix / "share/cglab/assets/textures/ground.png"));
  EXPECT_TRUE(fs::is_regular_file(prefix / "share/cglab/scenes/spheres.scene"));

  const Json paths = paths_of(installed, tmp.path());
  const fs::path share = prefix / "share" / "cglab";
  EXPECT_EQ(fs::path(paths["asset_roots"][0]["path"].string), share / "assets");
  EXPECT_TRUE(paths["asset_roots"][0]["exists"].boolean);
  EXPECT_EQ(fs::path(paths["scene_dirs"][0]["path"].string), share / "scenes");
  EXPECT_EQ(scene_names(paths), kListed);
  for (std::size_t i = 0; i < 4; ++i)  // the shipped scene files are the installed copies
    EXPECT_EQ(fs::path(paths["scenes"][i]["file"].string).parent_path(), fs::weakly_canonical(share / "scenes"));
  EXPECT_EQ(paths["spd_cache"].string.rfind((tmp.path() / ".cache" / "cglab").string(), 0), 0u)
      << paths["spd_cache"].string;

  // The installed binary renders the textured flight lab and a ray-traced scene.
  EXPECT_EQ(run_shell(clean_env(tmp.path()) + "'" + installed.string() + "' shot flight --size 320x240 -o '" +
                      (tmp.path() / "f.png").string() + "'"),
            0);
  EXPECT_EQ(run_shell(clean_env(tmp.path()) + "'" + installed.string() + "' shot raytrace --size 320x240 -o '" +
                      (tmp.path() / "r.png").string() + "'"),
            0);
}

TEST(Install, CopiedBinaryFallsBackToItsSourceTree) {
  const cglab::testing::ScratchFolder tmp("cglab-install");
  const fs::path copy = tmp.path() / "elsewhere" / "cglab";
  fs::create_directories(copy.parent_path());
  fs::copy_file(CGLAB_BINARY, copy);
  const Json paths = paths_of(copy, tmp.path());
  EXPECT_EQ(scene_names(paths), kListed);
  EXPECT_EQ(fs::path(paths["scenes"][0]["file"].string), fs::weakly_canonical(CGLAB_SOURCE_DIR "/scenes/glass.scene"));
}

TEST(Install, ScenesOptionAndEnvironmentAddFolders) {
  const cglab::testing::ScratchFolder tmp("cglab-install");
  fs::create_directories(tmp.path() / "a");
  fs::create_directories(tmp.path() / "b");
  cglab::testing::write_whole_file((tmp.path() / "a" / "mine.scene").string(), "image 4 4\nfrustum -1 1 -1 1 1\n");
  cglab::testing::write_whole_file((tmp.path() / "b" / "theirs.nff").string(), "v\n");
  const fs::path out = tmp.path() / "paths.json";
  ASSERT_EQ(run_shell("env CGLAB_SCENES='" + (tmp.path() / "b").string() + "' HOME='" + tmp.path().string() +
                      "' '" CGLAB_BINARY "' paths --json --scenes '" + (tmp.path() / "a").string() + "' > '" +
                      out.string() + "'"),
            0);
  const Json paths = JsonParser::parse(cglab::testing::read_whole_file(out.string()));
  const auto names = scene_names(paths);
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[0], "mine.scene");
  EXPECT_EQ(names[1], "theirs.nff");
  const auto bad =
      cglab::testing::run_cglab("paths --scenes '" + (tmp.path() / "nope").string() + "'", (tmp.path() / "x").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("not a folder"), std::string::npos) << bad.err;
}

// Choosing an SPD scene in the ray-casting lab generates it into the cache on first use — the
// same text `cglab spd NAME` prints — and renders it.
TEST(Install, LabGeneratesAnSpdSceneIntoTheCacheOnFirstUse) {
  const cglab::testing::ScratchFolder tmp("cglab-install");
  const std::string env = "env XDG_CACHE_HOME='" + (tmp.path() / "cache").string() + "' ";
  const fs::path balls = tmp.path() / "balls.png", spheres = tmp.path() / "spheres.png";
  ASSERT_EQ(run_shell(env + "'" CGLAB_BINARY "' shot raytrace --size 96x96 --set scene=balls.nff -o '" +
                      balls.string() + "'"),
            0);
  ASSERT_EQ(run_shell(env + "'" CGLAB_BINARY "' shot raytrace --size 96x96 --set scene=spheres.scene -o '" +
                      spheres.string() + "'"),
            0);
  std::vector<fs::path> cached;
  for (const auto& entry :
       fs::recursive_directory_iterator(tmp.path() / "cache" / "cglab"))  // (Mesa keeps its own cache there too)
    if (entry.is_regular_file()) cached.push_back(entry.path());
  ASSERT_EQ(cached.size(), 1u);
  EXPECT_EQ(cached[0].filename(), fs::path("balls.nff"));
  ASSERT_EQ(run_shell("'" CGLAB_BINARY "' spd balls -o '" + (tmp.path() / "printed.nff").string() + "'"), 0);
  // The cache entry is that text after its first line, which names the generator and holds the
  // hash of the rest (spd/scene_cache.h).
  const std::string entry = cglab::testing::read_whole_file(cached[0].string());
  EXPECT_EQ(entry.rfind("# cglab SPD cache: balls size 4 ", 0), 0u) << entry.substr(0, 80);
  EXPECT_EQ(entry.substr(entry.find('\n') + 1), cglab::testing::read_whole_file((tmp.path() / "printed.nff").string()));
  EXPECT_NE(cglab::testing::read_whole_file(balls.string()), cglab::testing::read_whole_file(spheres.string()));
}

}  // namespace
}  // namespace cglab
