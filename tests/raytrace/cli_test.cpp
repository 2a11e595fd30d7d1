// `cglab raytrace render` run as a separate process (CGLAB_BINARY), as docs/reference.md specifies it:
// PNG output with row 0 at the top, --ids as 16-bit object ids, --stats JSON as stderr's last line,
// FILE:LINE errors with a non-zero exit, and every example scene in scenes/ rendering.
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "support/json_reader.h"
#include "support/run_command.h"

using cglab::testing::run_cglab;
using cglab::testing::write_whole_file;

namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab_raytrace_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Sphere 1 straight ahead (upper half of the image), plane 2 as the floor (y = −1) below it.
const char* kScene =
    "image 9 7\n"
    "frustum -1 1 -1 1 1\n"
    "ambient 1 1 1\n"
    "material red ka 1 0 0\n"
    "material gray ka 0.5 0.5 0.5\n"
    "sphere 0 0.5 -4 1 red\n"
    "plane 0 1 0 -1 gray\n";

}  // namespace

TEST(RaytraceCli, RendersImageIdsAndStats) {
  const std::string scene = scratch("ids.scene"), png = scratch("ids.png"), ids = scratch("ids16.png");
  write_whole_file(scene, kScene);
  const auto r = run_cglab("raytrace render '" + scene + "' -o '" + png + "' --ids '" + ids + "' --stats --threads 2",
                           scratch("run1"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::Image image = cglab::read_image(png);
  ASSERT_EQ(image.width, 9);
  ASSERT_EQ(image.height, 7);
  int w = 0, h = 0;
  const auto id = cglab::read_png_gray16(ids, &w, &h);
  ASSERT_EQ(w, 9);
  ASSERT_EQ(h, 7);
  // Pixel (i, j) = (4, 4) (j from the bottom) looks along (0, 1/3, −1): it meets the sphere
  // centered at y = 0.5, z = −4; in PNG rows that is row H − 1 − j = 2. Its color is ka·Ia = red.
  EXPECT_EQ(id[2 * 9 + 4], 1);
  EXPECT_EQ(image.at(4, 2)[0], 255);
  EXPECT_EQ(image.at(4, 2)[1], 0);
  // The bottom row (j = 0) looks down at 45°: the floor plane, id 2, gray round(127.5) = 128.
  EXPECT_EQ(id[6 * 9 + 4], 2);
  EXPECT_EQ(image.at(4, 6)[0], 128);
  // The top corners look up and past everything: background 0.
  EXPECT_EQ(id[0], 0);
  EXPECT_EQ(image.at(0, 0)[0], 0);
  // --stats: one JSON object, stderr's last line, with the contract's keys.
  const std::string last = r.err.substr(r.err.rfind('{'));
  for (const char* key :
       {"\"eye_rays\":63", "\"eye_hits\"", "\"reflect_rays\":0", "\"refract_rays\":0", "\"shadow_rays\":0",
        "\"rays\":63", "\"preprocess_seconds\"", "\"trace_seconds\"", "\"threads\":2"})
    EXPECT_NE(last.find(key), std::string::npos) << key << " in " << last;
}

TEST(RaytraceCli, BadSceneIsRefusedWithFileAndLine) {
  const std::string scene = scratch("bad.scene"), png = scratch("bad.png");
  write_whole_file(scene, std::string(kScene) + "\n# comment\nsphere 0 0 0 -2 red\n");
  std::filesystem::remove(png);
  const auto r = run_cglab("raytrace render '" + scene + "' -o '" + png + "'", scratch("run2"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cglab: " + scene + ":10: sphere radius must be > 0"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(png));
  const auto missing = run_cglab("raytrace render '" + scratch("none.scene") + "' -o '" + png + "'", scratch("run3"));
  EXPECT_NE(missing.status, 0);
  EXPECT_LT(missing.status, 128);
}

TEST(RaytraceCli, ExampleScenesRenderWithSpp) {
  for (const auto& entry : std::filesystem::directory_iterator(CGLAB_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".scene") continue;
    const std::string png = scratch(entry.path().stem().string() + ".png");
    const auto r =
        run_cglab("raytrace render '" + entry.path().string() + "' -o '" + png + "' --spp 2 --stats", scratch("run4"));
    ASSERT_EQ(r.status, 0) << entry.path() << ": " << r.err;
    const cglab::Image image = cglab::read_image(png);
    EXPECT_GT(image.width, 1);
    // Not one flat color: something was hit and shaded.
    bool varied = false;
    for (std::size_t k = 3; k < image.pixels.size() && !varied; ++k) varied = image.pixels[k] != image.pixels[k % 3];
    EXPECT_TRUE(varied) << entry.path();
  }
}

TEST(RaytraceCli, LabShowsTheRendererImageThroughGlDrawPixels) {
  // The lab fits the 200×150 image of part1-ids.scene into a 400×300 window at zoom 2; read back
  // from GL, every 2×2 block must be the pixel `raytrace render` writes for the same scene.
  const std::string scene = CGLAB_SOURCE_DIR "/scenes/part1-ids.scene";
  const std::string shot = scratch("lab_shot.png"), render = scratch("lab_render.png");
  const auto s = run_cglab(
      "shot raytrace -o '" + shot + "' --size 400x300 --set scene=part1-ids.scene --set budget_ms=0 --set passes=1",
      scratch("run5"));
  ASSERT_EQ(s.status, 0) << s.err;
  const auto r = run_cglab("raytrace render '" + scene + "' -o '" + render + "'", scratch("run6"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::Image a = cglab::read_image(shot), b = cglab::read_image(render);
  ASSERT_EQ(a.width, 400);
  ASSERT_EQ(b.width, 200);
  int mismatches = 0;
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      for (int c = 0; c < 3; ++c) mismatches += a.at(2 * x + 1, 2 * y + 1)[c] != b.at(x, y)[c];
  EXPECT_EQ(mismatches, 0);
}

// `cglab shot raytrace` shows the lab's first pass complete, whatever --frames and on
// every run — byte-identical PNGs for 1 and 5 frames, and at the scene's own size (zoom 1) the very
// pixels `cglab raytrace render` writes at --spp 1 (one ray per pixel center). The default
// budget_ms (30 ms a frame) stays set: the shot must not depend on it.
TEST(RaytraceCli, ShotRendersTheFirstPassCompletelyForAnyFrameCount) {
  const std::string scene = CGLAB_SOURCE_DIR "/scenes/spheres.scene";
  const std::string render = scratch("pass_render.png");
  const auto r = run_cglab("raytrace render '" + scene + "' -o '" + render + "'", scratch("run7"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::Image reference = cglab::read_image(render);
  ASSERT_EQ(reference.width, 320);
  ASSERT_EQ(reference.height, 240);
  std::vector<std::string> bytes;
  for (const char* frames : {"1", "5", "1"}) {
    const std::string shot = scratch(std::string("pass_shot_") + frames + ".png");
    const auto s = run_cglab(
        "shot raytrace -o '" + shot + "' --size 320x240 --set scene=spheres.scene --set threads=2 --frames " + frames,
        scratch("run8"));
    ASSERT_EQ(s.status, 0) << s.err;
    bytes.push_back(cglab::testing::read_whole_file(shot));
    const cglab::Image image = cglab::read_image(shot);
    ASSERT_EQ(image.width, 320);
    int mismatches = 0;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x)
        for (int c = 0; c < 3; ++c) mismatches += image.at(x, y)[c] != reference.at(x, y)[c];
    EXPECT_EQ(mismatches, 0) << "--frames " << frames;
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
}

// `cglab bench raytrace --quick --json`: one row per SPD balls size factor 2 … 5,
// rays/s on one thread, with the scene's object count — (9^(N+1) − 1)/8 spheres plus the floor.
TEST(RaytraceCli, BenchHasSpdBallsRowsWithTheirObjectCounts) {
  const auto r = run_cglab("bench raytrace --quick --json", scratch("bench"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::testing::Json json = cglab::testing::JsonParser::parse(r.out);
  long long spheres = 1 + 9;  // size 1: the root and its 9 children
  for (int size = 2; size <= 5; ++size) {
    spheres = spheres * 9 + 1;  // one more generation under every sphere, then the root again
    const std::string name = "spd-balls-" + std::to_string(size);
    bool found = false;
    for (const auto& row : json["results"].array) {
      if (row["name"].string != name) continue;
      found = true;
      EXPECT_EQ(row["threads"].number, 1);
      EXPECT_EQ(row["unit"].string, "rays/s");
      EXPECT_GT(row["value"].number, 0);
      EXPECT_EQ(row["objects"].number, static_cast<double>(spheres + 1)) << name;
    }
    EXPECT_TRUE(found) << name << " missing in " << r.out;
  }
  for (const auto& row : json["results"].array) {
    if (row["name"].string.rfind("spd-", 0) != 0) {
      EXPECT_FALSE(row.has("objects")) << row["name"].string;
    }
  }
}

// `--only SUBSTRING` keeps just the rows whose names contain it, with their peers' rows: tetra's
// row and (where Embree is built in) Embree's, none of the other scenes'.
TEST(RaytraceCli, BenchOnlyRunsTheRowsNamed) {
  const auto r = run_cglab("bench raytrace --quick --json --only spd-tetra", scratch("bench-only"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::testing::Json json = cglab::testing::JsonParser::parse(r.out);
  bool ours = false;
  for (const auto& row : json["results"].array) {
    const std::string& name = row["name"].string;
    ours = ours || name == "spd-tetra-triangles";
    EXPECT_TRUE(name == "spd-tetra-triangles" || name == "peer-embree-spd-tetra-triangles") << name;
  }
  EXPECT_TRUE(ours) << r.out;
}

// The render-path rows (render() with its frame and shading, 1 and 2 threads) beside Embree's, and
// one whole-render row per SPD scene on 1 and 2 threads with its object count: `--only render-`
// names both groups.
TEST(RaytraceCli, BenchHasRenderPathAndWholeSpdRenderRows) {
  const auto r = run_cglab("bench raytrace --quick --json --only render-", scratch("bench-render"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::testing::Json json = cglab::testing::JsonParser::parse(r.out);
  const auto count = [&](const std::string& name, int threads) {
    int n = 0;
    for (const auto& row : json["results"].array)
      if (row["name"].string == name && row["threads"].number == threads && row["value"].number > 0 &&
          row["unit"].string == "rays/s")
        ++n;
    return n;
  };
  for (const char* size : {"1k", "10k", "100k"}) {
    const std::string name = std::string("render-dense-") + size + "-spheres";
    EXPECT_EQ(count(name, 1), 1) << name << " in " << r.out;
    EXPECT_EQ(count(name, 2), 1) << name << " in " << r.out;
  }
  for (const char* scene : {"balls", "gears", "mount", "rings", "teapot", "tetra", "tree"}) {
    const std::string name = std::string("spd-render-") + scene;
    EXPECT_EQ(count(name, 1), 1) << name << " in " << r.out;
    EXPECT_EQ(count(name, 2), 1) << name << " in " << r.out;
    for (const auto& row : json["results"].array)
      if (row["name"].string == name) {
        EXPECT_GT(row["objects"].number, 0) << name;
      }
  }
}
