// spd/scene_catalog and spd/scene_cache: which scenes the ray-casting lab lists, in
// which order, and the cache that generates an SPD scene once, on first use.
#include "spd/scene_catalog.h"

#include <gtest/gtest.h>

#include <fstream>

#include "spd/scene_cache.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab::spd {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "# scene\n"; }

std::vector<std::string> names(const std::vector<SceneEntry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.name);
  return out;
}

TEST(SceneCatalog, FilesByFolderThenTheSpdGeneratorsWithoutDuplicateNames) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const fs::path first = tmp.path() / "first", second = tmp.path() / "second";
  fs::create_directories(first / "sub.scene");  // a folder with a scene's extension is not a scene
  fs::create_directories(second);
  touch(first / "zeta.scene");
  touch(first / "alpha.nff");
  touch(first / "notes.txt");
  touch(second / "alpha.nff");  // same name as the first folder's: the first wins
  touch(second / "balls.nff");  // same name as a generator's: the file wins
  touch(second / "beta.scene");
  const auto entries = scene_catalog({first, tmp.path() / "missing", second, first});
  const std::vector<std::string> expected = {"alpha.nff", "zeta.scene", "balls.nff",  "beta.scene", "gears.nff",
                                             "mount.nff", "rings.nff",  "teapot.nff", "tetra.nff",  "tree.nff"};
  EXPECT_EQ(names(entries), expected);
  EXPECT_EQ(entries[0].file, fs::weakly_canonical(first / "alpha.nff"));
  EXPECT_EQ(entries[2].file, fs::weakly_canonical(second / "balls.nff"));
  EXPECT_EQ(entries[2].generator, nullptr);
  for (std::size_t i = 4; i < entries.size(); ++i) {
    EXPECT_TRUE(entries[i].file.empty()) << entries[i].name;
    ASSERT_NE(entries[i].generator, nullptr) << entries[i].name;
    EXPECT_EQ(std::string(entries[i].generator->name) + ".nff", entries[i].name);
  }
}

TEST(SceneCatalog, EveryGeneratorIsListedWithNoSceneFolders) {
  const auto entries = scene_catalog({});
  const std::vector<std::string> expected = {"balls.nff",  "gears.nff", "mount.nff", "rings.nff",
                                             "teapot.nff", "tetra.nff", "tree.nff"};
  EXPECT_EQ(names(entries), expected);
}

int g_writes = 0;
void write_one_sphere(NffWriter& out, int size) {
  ++g_writes;
  out.sphere({0, 0.5, -2}, size * 0.25);
}

TEST(SceneCache, GeneratesOnFirstUseOnlyAtTheDefaultSize) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  g_writes = 0;
  const fs::path file = cached_scene(fake, tmp.path() / "cache");
  EXPECT_EQ(file.filename(), fs::path("fake.nff"));
  EXPECT_EQ(file.parent_path().parent_path(), tmp.path() / "cache");
  EXPECT_EQ(cglab::testing::read_whole_file(file.string()), "s 0 0.5 -2 1\n");
  EXPECT_EQ(cached_scene(fake, tmp.path() / "cache"), file);
  EXPECT_EQ(g_writes, 1);  // the second call read the cache
  const SceneEntry entry{"fake.nff", {}, &fake};
  EXPECT_EQ(scene_file(entry, tmp.path() / "cache"), file);
  EXPECT_EQ(g_writes, 1);
}

TEST(SceneCache, AnUnusableCacheFolderIsAClearError) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  touch(tmp.path() / "blocked");  // a file where the cache folder would go
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  try {
    cached_scene(fake, tmp.path() / "blocked");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "blocked").string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cglab::spd
