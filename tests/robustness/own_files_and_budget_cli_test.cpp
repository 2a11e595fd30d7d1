// Hostile input through the real binary, second round (docs/hardening.md): a headless run whose
// requested state could not be reached fails with FILE:LINE and writes nothing; the files cglab
// opens on its own (the SPD cache, window.conf) cannot hang it or be planted; one memory budget
// refuses work before it allocates, with the estimate and the flag; echoed tokens are cut and
// escaped; long jobs say how far they are. Each case failed before (wrote the previous scene's
// picture and exited 0, hung, allocated gigabytes, echoed a megabyte, or said nothing).
#include <gtest/gtest.h>

#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "support/run_command.h"
#include "support/sanitized_build.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

namespace fs = std::filesystem;
using testing::read_whole_file;
using testing::run_cglab;
using testing::write_whole_file;

constexpr const char* kGoodScene =
    "image 32 24\nfrustum -1 1 -0.75 0.75 1\nlookat 0 0 4  0 0 0  0 1 0\nlight 2 2 2 1 1 1\n"
    "material red kd 1 0 0\nsphere 0 0 0 1 red\n";

class OwnFilesAndBudgetCli : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.at(name); }
  testing::CommandResult run(const std::string& arguments, const std::string& prefix = "") {
    // `timeout`: a run blocked on a FIFO ends with status 124 instead of hanging the suite.
    return run_cglab(arguments, path("run"), "timeout 60 env XDG_CACHE_HOME='" + path("cache") + "' " + prefix);
  }
  // A shot of the ray-tracing lab with the scenes of folder `scenes`, into `out` (which already
  // holds an older picture that a refused run must leave untouched).
  testing::CommandResult shot_raytrace(const std::string& options, const std::string& out) {
    write_whole_file(out, "previous picture");
    return run("shot raytrace --size 64x48 --scenes '" + path("scenes") + "' -q " + options + " -o '" + out + "'");
  }
  void SetUp() override {
    fs::create_directories(path("scenes"));
    write_whole_file(path("scenes/good.scene"), kGoodScene);
    write_whole_file(path("scenes/broken.scene"), "image 8 8\nfrustum -1 1 -1 1 1\nmaterial m\nsphere 0 0 0 -1 m\n");
  }
  testing::ScratchFolder scratch_{"cglab-own-files-cli"};
};

// Exit status 1, one line `cglab: FILE:LINE: …`, the older output untouched.
void expect_refused_at(const testing::CommandResult& r, const std::string& file_line, const std::string& out) {
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("cglab: " + file_line, 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(read_whole_file(out), "previous picture");
}

TEST_F(OwnFilesAndBudgetCli, ABrokenSceneChosenBySetOrReplayFailsTheShot) {
  const std::string out = path("x.png"), broken = path("scenes/broken.scene");
  expect_refused_at(shot_raytrace("--set scene=broken.scene", out), broken + ":4: ", out);
  write_whole_file(path("r.replay"), "0 set scene=good.scene\n0 set scene=broken.scene\n");
  expect_refused_at(shot_raytrace("--replay '" + path("r.replay") + "'", out), broken + ":4: ", out);
  // The good scene alone still renders.
  const auto good = shot_raytrace("--set scene=good.scene", out);
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(read_whole_file(out).substr(1, 3), "PNG");
}

TEST_F(OwnFilesAndBudgetCli, TheDefaultSceneFromTheUsersFolderMustLoadAsAsked) {
  // The lab opens on spheres.scene, the user's own before the shipped one. Broken, or too large
  // for the budget, it was shown as "no scene" or silently at a lowered scale, and the shot exited 0.
  const std::string out = path("d.png"), own = path("scenes/spheres.scene");
  write_whole_file(own, "image 8 8\nfrustum -1 1 -1 1 1\nbogus\n");
  expect_refused_at(shot_raytrace("", out), own + ":3: ", out);
  write_whole_file(own, "image 4000 4000\nfrustum -1 1 -1 1 1\nlookat 0 0 4  0 0 0  0 1 0\n");
  const auto big = shot_raytrace("--max-memory 64M", out);
  EXPECT_EQ(big.status, 2) << big.err;
  EXPECT_NE(big.err.find("a 4000x4000 render needs about "), std::string::npos) << big.err;
  EXPECT_EQ(read_whole_file(out), "previous picture");
  // Another scene chosen on the command line is what the shot shows, whatever the default did.
  for (const char* choice : {"--set scene=good.scene", "--set scale=5"}) {
    const auto chosen = shot_raytrace(std::string(choice) + " --max-memory 64M", out);
    EXPECT_EQ(chosen.status, 0) << choice << ": " << chosen.err;
    EXPECT_EQ(read_whole_file(out).substr(1, 3), "PNG") << choice;
  }
  // A replayed scene change over the budget is the budget's refusal (exit 2), naming the line.
  write_whole_file(path("big.replay"), "0 set scene=good.scene\n3 set scene=spheres.scene\n");
  const auto replayed = shot_raytrace("--max-memory 64M --replay '" + path("big.replay") + "'", out);
  EXPECT_EQ(replayed.status, 2) << replayed.err;
  EXPECT_EQ(replayed.err.rfind("cglab: " + path("big.replay") + ":2: a 4000x4000 render needs about ", 0), 0u)
      << replayed.err;
  EXPECT_EQ(read_whole_file(out), "previous picture");
}

TEST_F(OwnFilesAndBudgetCli, AMalformedCurveLoadedByTheParticlesLabFailsTheShot) {
  const std::string out = path("p.png"), curve = path("bad.curve");
  write_whole_file(curve, "0 0 0\n1 1 1\n2 2\n");
  write_whole_file(out, "previous picture");
  expect_refused_at(run("shot particles --size 64x48 -q --input 'curve.load:" + curve + "' -o '" + out + "'"),
                    curve + ":3: ", out);
  write_whole_file(path("c.replay"), "0 action curve.load:" + curve + "\n");
  expect_refused_at(run("shot particles --size 64x48 -q --replay '" + path("c.replay") + "' -o '" + out + "'"),
                    curve + ":3: ", out);
}

// The SPD cache entry of balls.nff, as the lab finds it under XDG_CACHE_HOME.
fs::path balls_entry(const fs::path& cache) {
  for (const auto& e : fs::recursive_directory_iterator(cache))
    if (e.path().filename() == "balls.nff") return e.path();
  return {};
}

TEST_F(OwnFilesAndBudgetCli, SpdCacheEntriesThatAreNotRegularFilesAreRefusedAtOnce) {
  const std::string out = path("s.png"), reference = path("reference.png");
  const auto first = run("shot raytrace --size 64x48 -q --set scene=balls.nff -o '" + reference + "'");
  ASSERT_EQ(first.status, 0) << first.err;
  const fs::path entry = balls_entry(path("cache"));
  ASSERT_FALSE(entry.empty());
  const std::string target = path("elsewhere.nff");
  write_whole_file(target, "s 0 0 0 1\n");
  struct Case {
    std::string what;
    std::function<void()> plant;
  };
  const Case cases[] = {
      {"a FIFO", [&] { ASSERT_EQ(::mkfifo(entry.c_str(), 0600), 0); }},  // hung the shot before
      {"a symbolic link", [&] { fs::create_symlink(target, entry); }},
      {"a symbolic link", [&] { fs::create_symlink("/dev/zero", entry); }},
      {"a directory", [&] { fs::create_directory(entry); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    fs::remove_all(entry);
    c.plant();
    write_whole_file(out, "previous picture");
    const auto r = run("shot raytrace --size 64x48 -q --set scene=balls.nff -o '" + out + "'");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(entry.string() + ": not a regular file (" + c.what + ")"), std::string::npos) << r.err;
    EXPECT_EQ(read_whole_file(out), "previous picture");
  }
  EXPECT_EQ(read_whole_file(target), "s 0 0 0 1\n");
  // A corrupt or truncated entry is not the generator's own: generated again, and the picture is
  // the one a fresh cache gives (before: the previous scene's picture, exit 0).
  fs::remove_all(entry);
  ASSERT_EQ(run("shot raytrace --size 64x48 -q --set scene=balls.nff -o '" + out + "'").status, 0);
  const std::string whole = read_whole_file(entry.string());
  for (const std::string& planted : {whole.substr(0, whole.size() / 2), std::string("s 0 0 0 -1\n")}) {
    write_whole_file(entry.string(), planted);
    const auto r = run("shot raytrace --size 64x48 -q --set scene=balls.nff -o '" + out + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_whole_file(out), read_whole_file(reference));
    EXPECT_EQ(read_whole_file(entry.string()), whole);
  }
}

TEST_F(OwnFilesAndBudgetCli, WithoutHomeTheCacheAndSettingsGoToThePasswordDatabasesHome) {
  const passwd* entry = ::getpwuid(::getuid());
  ASSERT_NE(entry, nullptr);
  const auto r = run_cglab("paths --json", path("run"), "env -u HOME -u XDG_CACHE_HOME -u XDG_CONFIG_HOME");
  ASSERT_EQ(r.status, 0) << r.err;
  // Before: $TMPDIR/cglab-UID/, a folder anybody could have made first.
  EXPECT_NE(r.out.find(std::string("\"spd_cache\":\"") + entry->pw_dir + "/.cache/cglab/spd-"), std::string::npos)
      << r.out;
}

TEST_F(OwnFilesAndBudgetCli, WorkOverTheMemoryBudgetIsRefusedBeforeItAllocates) {
  write_whole_file(path("huge.scene"), "image 16384 16384\nfrustum -1 1 -1 1 1\n");  // 142 bytes, 14 GB before
  const auto render = run("raytrace render '" + path("huge.scene") + "' -o '" + path("h.png") + "'");
  EXPECT_EQ(render.status, 2) << render.err;
  EXPECT_NE(render.err.find("a 16384x16384 render of " + path("huge.scene") +
                            " needs about 16 GiB, over the memory "
                            "budget of "),
            std::string::npos)
      << render.err;
  EXPECT_NE(render.err.find("(raise it with --max-memory SIZE or CGLAB_MAX_MEMORY)"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("h.png")));
  // The flag and the variable set the budget: 32x24 at 64 bytes a pixel is 48 KiB.
  write_whole_file(path("small.scene"), kGoodScene);
  EXPECT_EQ(run("raytrace render '" + path("small.scene") + "' -o '" + path("s.png") + "' --max-memory 40K").status, 2);
  EXPECT_EQ(
      run("raytrace render '" + path("small.scene") + "' -o '" + path("s.png") + "'", "CGLAB_MAX_MEMORY=40K").status,
      2);
  EXPECT_EQ(run("raytrace render '" + path("small.scene") + "' -o '" + path("s.png") + "' --max-memory 1M").status, 0);
  const auto bad = run("raytrace render '" + path("small.scene") + "' -o '" + path("s.png") + "' --max-memory lots");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--max-memory expects a size such as 512M or 8G, found 'lots'"), std::string::npos) << bad.err;
  // The lab: a scene too large for the budget, and a scale that makes one too large (32768² before).
  write_whole_file(path("scenes/wide.scene"), "image 600 600\nfrustum -1 1 -1 1 1\n");
  const std::string out = path("w.png");
  const auto scaled = shot_raytrace("--set scene=wide.scene --set scale=200 --max-memory 64M", out);
  EXPECT_EQ(scaled.status, 2) << scaled.err;
  EXPECT_NE(scaled.err.find("a 1200x1200 render needs about 88 MiB"), std::string::npos) << scaled.err;
  EXPECT_EQ(read_whole_file(out), "previous picture");
  // The raster frame buffer: 1024² at 12 bytes a pixel is 12 MiB.
  const auto raster =
      run("raster render --size 1024x1024 --tri 0,0,9,0,0,9 -o '" + path("r.png") + "' --max-memory 4M");
  EXPECT_EQ(raster.status, 2) << raster.err;
  EXPECT_NE(raster.err.find("a 1024x1024 frame buffer needs about 12 MiB"), std::string::npos) << raster.err;
  // Particles: 5·10^7 took 10.7 GB before.
  const auto particles = run("particles run --set count=50000000 --steps 1");
  EXPECT_EQ(particles.status, 2) << particles.err;
  EXPECT_NE(particles.err.find("a run of 50000000 particles needs about "), std::string::npos) << particles.err;
  EXPECT_TRUE(particles.out.empty());
  // --state-in is held to the same budget while it is read (67.5 million rows ran out of memory).
  std::string csv = "id,px,py,pz,vx,vy,vz,mass,life\n";
  for (int i = 0; i < 70000; ++i) csv += std::to_string(i) + ",0,0,0,0,0,0,1,5\n";
  write_whole_file(path("many.csv"), csv);
  const auto state = run("particles run --state-in '" + path("many.csv") + "' --max-memory 20M");
  EXPECT_EQ(state.status, 2) << state.err;
  EXPECT_NE(state.err.find("a state of more than 65536 particles (" + path("many.csv") + ") needs about"),
            std::string::npos)
      << state.err;
  EXPECT_EQ(run("particles run --state-in '" + path("many.csv") + "' --state-out '" + path("o.csv") + "'").status, 0);
}

TEST_F(OwnFilesAndBudgetCli, CurveSamplesAreStreamedNotHeldASegmentAtATime) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a sanitizer's shadow memory does not run under a virtual memory limit";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "a sanitizer's shadow memory does not run under a virtual memory limit";
#endif
#endif
  write_whole_file(path("c.curve"), "0 0\n4 0\n4 4\n");
  // 10^7 steps of one segment are some 500 MB of CSV: before, all of it was held before the first
  // byte was written (and under a 400 MB limit, nothing was); now the first bytes come at once.
  const std::string command = "ulimit -v 400000; '" CGLAB_BINARY "' curve sample '" + path("c.curve") +
                              "' --steps 10000000 | head -c 100000 | wc -c";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char text[64] = {};
  const std::size_t n = std::fread(text, 1, sizeof text - 1, pipe);
  ::pclose(pipe);
  EXPECT_EQ(std::string(text, n), "100000\n");
}

TEST_F(OwnFilesAndBudgetCli, EchoedTokensAreCutAndEscapedInOnePlace) {
  const std::string long_key(100000, 'k');
  const auto set = run("shot raster --size 64x48 -o '" + path("e.png") + "' --set '" + long_key + "=1'");
  EXPECT_EQ(set.status, 2);
  EXPECT_LT(set.err.size(), 400u) << set.err.size();  // the whole key before: 100 kB of error
  EXPECT_NE(set.err.find("unknown parameter '" + std::string(40, 'k') + "\u2026' (100000 bytes)"), std::string::npos)
      << set.err;
  // U+202E (right-to-left override) and U+2066 (isolate) would reorder the line they are echoed on.
  const auto bidi = run("curve sample c.curve --steps 2 --method \"$(printf 'abc\\342\\200\\256def\\342\\201\\246')\"");
  EXPECT_EQ(bidi.status, 2);
  EXPECT_NE(bidi.err.find("'abc\\xE2\\x80\\xAEdef\\xE2\\x81\\xA6'"), std::string::npos) << bidi.err;
  EXPECT_EQ(bidi.err.find("\u202e"), std::string::npos);
  const auto action = run("shot raster --size 64x48 -o '" + path("e.png") + "' --input \"$(printf '\\342\\200\\256')" +
                          long_key + "\"");
  EXPECT_EQ(action.status, 2);
  EXPECT_LT(action.err.size(), 400u) << action.err.size();
  EXPECT_NE(action.err.find("unknown action '\\xE2\\x80\\xAE" + std::string(37, 'k') + "\u2026' (100003 bytes)"),
            std::string::npos)
      << action.err;
}

TEST_F(OwnFilesAndBudgetCli, LongJobsSayHowFarTheyAreOnStderr) {
  // Long enough to pass the 2 s of silence on any machine. The turbulent wind keeps the step on
  // its plain passes, whose speed does not hang on the CPU's vector width (the fused AVX-512 step
  // ran 10^9 steps in under 2 s): 10^8 turbulent steps take about 8 s here, and half of them about
  // 6 s in a sanitized build.
  const char* count = testing::kSanitizedBuild ? "50000" : "100000";
  const auto r = run(std::string("particles run --set count=") + count +
                     " --set turbulence=0.5 --steps 1000 --state-out /dev/null");
  ASSERT_EQ(r.status, 0) << r.err;
  // Not a terminal: whole lines, each with the share done and what is left.
  EXPECT_EQ(r.err.rfind("cglab: particles run: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" of 1000 steps), "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" left\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
}

}  // namespace
}  // namespace cglab
