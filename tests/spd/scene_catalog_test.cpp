// spd/scene_catalog and spd/scene_cache: which scenes the ray-casting lab lists, in
// which order, and the cache that generates an SPD scene once, on first use.
#include "spd/scene_catalog.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "core/error.h"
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

// FNV-1a 64 of `bytes`, written out from its definition (offset basis, then xor and multiply).
std::string fnv1a_hex(const std::string& bytes) {
  unsigned long long hash = 14695981039346656037ULL;
  for (const unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ULL;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", hash);
  return text;
}

TEST(SceneCache, GeneratesOnFirstUseOnlyAtTheDefaultSize) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  g_writes = 0;
  const fs::path cache = tmp.path() / "cache";
  const CachedScene scene = cached_scene(fake, cache, cache);
  EXPECT_EQ(scene.file.filename(), fs::path("fake.nff"));
  EXPECT_EQ(scene.file.parent_path().parent_path(), cache);
  const std::string body = "s 0 0.5 -2 1\n";
  const std::string expected = "# cglab SPD cache: fake size 4 generator r" + std::to_string(kGeneratorRevision) +
                               " fnv1a64 " + fnv1a_hex(body) + "\n" + body;
  EXPECT_EQ(cglab::testing::read_whole_file(scene.file.string()), expected);
  EXPECT_EQ(scene.text, expected);
  EXPECT_EQ(cached_scene(fake, cache, cache).text, expected);
  EXPECT_EQ(g_writes, 1);  // the second call read the cache
  // The folders cglab made are its own: mode 0700.
  EXPECT_EQ(fs::status(cache).permissions() & fs::perms::all, fs::perms::owner_all);
  EXPECT_EQ(fs::status(scene.file.parent_path()).permissions() & fs::perms::all, fs::perms::owner_all);
}

TEST(SceneCache, AnEntryThatIsNotTheGeneratorsOwnIsGeneratedAgain) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  const fs::path cache = tmp.path() / "cache";
  const CachedScene first = cached_scene(fake, cache, cache);
  const std::string good = first.text;
  // Truncated, corrupted, replaced by another scene with an old header, emptied.
  for (const std::string& planted : {good.substr(0, good.size() - 3), good.substr(0, good.size() - 2) + "9\n",
                                     good.substr(0, good.find('\n') + 1) + "s 0 0 0 1000\n", std::string()}) {
    cglab::testing::write_whole_file(first.file.string(), planted);
    g_writes = 0;
    EXPECT_EQ(cached_scene(fake, cache, cache).text, good);
    EXPECT_EQ(g_writes, 1);
    EXPECT_EQ(cglab::testing::read_whole_file(first.file.string()), good);
  }
}

TEST(SceneCache, AnEntryThatIsNotARegularFileIsRefusedAtOnce) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  const fs::path cache = tmp.path() / "cache";
  const fs::path file = cached_scene(fake, cache, cache).file;
  const std::string other = (tmp.path() / "elsewhere.nff").string();
  cglab::testing::write_whole_file(other, "s 0 0 0 1\n");
  struct Case {
    std::string what;
    std::function<void()> plant;
  };
  const Case cases[] = {
      {"a FIFO", [&] { ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0); }},
      {"a symbolic link", [&] { fs::create_symlink(other, file); }},
      {"a symbolic link", [&] { fs::create_symlink("/dev/zero", file); }},
      {"a directory", [&] { fs::create_directory(file); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    fs::remove_all(file);
    c.plant();
    // The old cache opened a FIFO for writing and waited for a reader forever.
    try {
      cached_scene(fake, cache, cache);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file (" + c.what + ")"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(cglab::testing::read_whole_file(other), "s 0 0 0 1\n");  // never written through the link
}

TEST(SceneCache, AFolderOthersMayWriteInIsRefused) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  const fs::path cache = tmp.path() / "cglab-1000";
  fs::create_directory(cache);
  fs::permissions(cache, fs::perms::all);  // 0777, as anybody's mkdir in /tmp may leave it
  try {
    cached_scene(fake, cache / "spd-x", cache);
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(cache.string() + ": is not private: others may write in it (mode 0777)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(cache / "spd-x"));
  fs::permissions(cache, fs::perms::owner_all);
  fs::remove(cache);
  fs::create_directory_symlink(tmp.path(), cache);  // a link planted where the folder would be
  EXPECT_THROW(cached_scene(fake, cache / "spd-x", cache), Error);
  EXPECT_FALSE(fs::exists(tmp.path() / "spd-x"));
  if (::geteuid() == 0) {  // only root can give a folder away: the owner check
    fs::remove(cache);
    fs::create_directory(cache);
    fs::permissions(cache, fs::perms::owner_all);
    ASSERT_EQ(::chown(cache.c_str(), 12345, 12345), 0);
    try {
      cached_scene(fake, cache / "spd-x", cache);
      ADD_FAILURE() << "expected an error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("is not private: owned by user 12345, not 0"), std::string::npos)
          << e.what();
    }
  }
}

TEST(SceneCache, AnUnusableCacheFolderIsAClearError) {
  const cglab::testing::ScratchFolder tmp("cglab-catalog");
  touch(tmp.path() / "blocked");  // a file where the cache folder would go
  const Generator fake{"fake", 4, 1, 8, "one sphere", write_one_sphere};
  try {
    cached_scene(fake, tmp.path() / "blocked", tmp.path() / "blocked");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "blocked").string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cglab::spd
