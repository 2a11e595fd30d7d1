// `cglab raster render` as docs/reference.md specifies it, run as a separate process (CGLAB_BINARY):
// the PNG's pixels (row 0 at the top) against the exact closed-triangle rule and the vertex
// colors, several triangles drawn in order, far-outside vertices, and one-line errors.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/image.h"
#include "exact_coverage.h"
#include "raster_cli_support.h"

namespace cglab::raster {
namespace {

using testing::output_path;
using testing::pixel;
using testing::Result;
using testing::run;

TEST(RasterCli, RendersOneTriangleByTheClosedTriangleRule) {
  const std::string out = output_path("one.png");
  const Result r = run("raster render --size 40x30 --tri 2,3,37,9,12,28 --colors 255,0,0,0,255,0,0,0,255 -o " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const Image image = read_image(out);
  ASSERT_EQ(image.width, 40);
  ASSERT_EQ(image.height, 30);
  const Vertex a{2, 3, {}}, b{37, 9, {}}, c{12, 28, {}};
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const auto p = pixel(image, x, y);
      EXPECT_EQ(p[0] + p[1] + p[2] > 0, testing::inside_closed_triangle(a, b, c, x, y)) << x << "," << y;
    }
  // The vertices are pixel centers: each carries its own color exactly; y grows upward.
  EXPECT_EQ(pixel(image, 2, 3), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(pixel(image, 37, 9), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(pixel(image, 12, 28), (std::array<int, 3>{0, 0, 255}));
}

TEST(RasterCli, DrawsRepeatedTrianglesInOrderAndClipsFarVertices) {
  const std::string out = output_path("two.png");
  // First a triangle covering the whole buffer from far away (white), then a small gray one on top;
  const Result r =
      run("raster render --size 16x12 --tri=-1000000,-1000000,1000000,-1000000,0,1000000 "
          "--colors 255,255,255,255,255,255,255,255,255 --tri 3,3,9,3,3,9 --colors 80,80,80,80,80,80,80,80,80 -o " +
          out);
  ASSERT_EQ(r.status, 0) << r.output;
  const Image image = read_image(out);
  const Vertex a{3, 3, {}}, b{9, 3, {}}, c{3, 9, {}};
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const int expected = testing::inside_closed_triangle(a, b, c, x, y) ? 80 : 255;
      EXPECT_EQ(pixel(image, x, y), (std::array<int, 3>{expected, expected, expected})) << x << "," << y;
    }
}

TEST(RasterCli, DefaultColorsAreRedGreenBlueOnBlack) {
  const std::string out = output_path("default.png");
  ASSERT_EQ(run("raster render --size 10x10 --tri 0,0,9,0,0,9 -o " + out).status, 0);
  const Image image = read_image(out);
  EXPECT_EQ(pixel(image, 0, 0), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(pixel(image, 9, 0), (std::array<int, 3>{0, 255, 0}));
  EXPECT_EQ(pixel(image, 0, 9), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(pixel(image, 9, 9), (std::array<int, 3>{0, 0, 0}));
}

// `cglab bench raster --quick --json` (docs/reference.md, "Benchmarks"): the four results, threads 1,
// positive throughputs in the contract's units.
// The lab's first frame is the assignment's own glDrawPixels output, nothing drawn over
// it — every window pixel of `cglab shot raster` is either the pixel `cglab raster render` writes
// for the same triangle (as an 8 × 8 block: 80 × 60 at zoom 8 is 640 × 480, centered in 660 × 500)
// or the window's clear color. The teaching overlay is one action (key o) away.
TEST(RasterCli, ShotShowsOnlyTheFrameBufferUntilTheOverlayIsAsked) {
  const std::string tri = "3,4,70,12,30,57", clicks = "click:3,4 click:70,12 click:30,57";
  const std::string reference = output_path("lab_reference.png");
  ASSERT_EQ(run("raster render --size 80x60 --tri " + tri + " --colors 255,0,0,0,255,0,0,0,255 -o " + reference).status,
            0);
  const Image frame = read_image(reference);
  const auto differing_pixels = [&](const std::string& input) {
    const std::string shot = output_path("lab_shot.png");
    const Result r = run("shot raster --size 660x500 -o " + shot + " --input '" + input + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    const Image image = read_image(shot);
    EXPECT_EQ(image.width, 660);
    int differing = 0;
    for (int y = 0; y < 500; ++y)
      for (int x = 0; x < 660; ++x) {
        const bool inside = x >= 10 && x < 650 && y >= 10 && y < 490;
        const auto expected = inside ? pixel(frame, (x - 10) / 8, (y - 10) / 8) : std::array<int, 3>{41, 43, 48};
        differing += pixel(image, x, y) != expected;
      }
    return differing;
  };
  EXPECT_EQ(differing_pixels(clicks), 0);
  EXPECT_GT(differing_pixels("overlay " + clicks), 1000);  // border, edges, scan-line ticks and spans
}

TEST(RasterCli, BenchReportsItsResultsAndThePeer) {
  const Result r = run("bench raster --quick --json");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const std::string name :
       {"large-triangles", "small-triangles", "peer-llvmpipe-large-triangles", "peer-llvmpipe-small-triangles"}) {
    const std::size_t at = r.output.find("{\"name\":\"" + name + "\"");
    ASSERT_NE(at, std::string::npos) << name << ": " << r.output;
    const std::string entry = r.output.substr(at, r.output.find('}', at) - at);
    EXPECT_NE(entry.find("\"threads\":1,"), std::string::npos) << entry;
    const std::size_t value = entry.find("\"value\":");
    ASSERT_NE(value, std::string::npos) << entry;
    EXPECT_GT(std::stod(entry.substr(value + 8)), 0.0) << entry;
    const char* unit = name.find("large") != std::string::npos ? "\"unit\":\"pixels/s\"" : "\"unit\":\"triangles/s\"";
    EXPECT_NE(entry.find(unit), std::string::npos) << entry;
  }
}

TEST(RasterCli, BadArgumentsAreOneLineErrors) {
  const std::string out = output_path("bad.png");
  const std::string tri = " --tri 0,0,5,0,0,5";
  for (const std::string& bad :
       {"raster render --size 8x8" + tri,                                                  // no -o
        "raster render --size 8x8 -o " + out,                                              // no --tri
        "raster render --size 8x8 --tri 0,0,5,0,0 -o " + out,                              // five numbers
        "raster render --size 8x8 --tri 0,0,5,0,0,5,1 -o " + out,                          // seven
        "raster render --size 8x8 --tri 0,0,5.5,0,0,5 -o " + out,                          // not an integer
        "raster render --size 8x8 --tri 0,0,5,,0,5 -o " + out,                             // empty
        "raster render --size 8x8 --tri 0,0,500000000,0,0,5 -o " + out,                    // beyond the limit
        "raster render --size 8x8" + tri + " --colors 0,0,0,0,0,0,0,0,256 -o " + out,      // color > 255
        "raster render --size 8x8" + tri + " --colors 0,0,0 -o " + out,                    // too few colors
        "raster render --size 8x8" + tri + tri + " --colors 1,1,1,1,1,1,1,1,1 -o " + out,  // 2 tri, 1 colors
        "raster render --size 0x8" + tri + " -o " + out,                                   // bad size
        "raster render --size 8" + tri + " -o " + out,
        "raster draw --size 8x8" + tri + " -o " + out,  // unknown action
        "raster render --size 8x8" + tri + " --frobnicate -o " + out}) {
    const Result r = run(bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_LT(r.status, 128) << bad;
    EXPECT_EQ(r.output.rfind("cglab: ", 0), 0u) << bad << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << bad << ": " << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  const Result unwritable = run("raster render --size 8x8" + tri + " -o /nonexistent-dir/x.png");
  EXPECT_NE(unwritable.status, 0);
  EXPECT_EQ(std::count(unwritable.output.begin(), unwritable.output.end(), '\n'), 1) << unwritable.output;
}

}  // namespace
}  // namespace cglab::raster
