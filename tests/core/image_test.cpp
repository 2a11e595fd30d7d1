// Image I/O: PNG round trips (8-bit and 16-bit), PPM P3/P6 reading.
#include "core/image.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace cglab {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cglab-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

void write_raw(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(Image, PngRoundTripIsExact) {
  Image img(5, 3, 3);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<std::uint8_t>(i * 17);
  const auto path = temp_path("rt.png");
  write_png(path, img);
  const Image back = read_image(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, img.pixels);
  std::filesystem::remove(path);
}

TEST(Image, Gray16RoundTripKeepsFullRange) {
  std::vector<std::uint16_t> ids = {0, 1, 255, 256, 65535, 1234};
  const auto path = temp_path("ids.png");
  write_png_gray16(path, 3, 2, ids);
  int w = 0, h = 0;
  EXPECT_EQ(read_png_gray16(path, &w, &h), ids);
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 2);
  std::filesystem::remove(path);
}

TEST(Image, FlipPutsBottomRowOnTop) {
  Image img(1, 2, 3);
  img.at(0, 0)[0] = 10;
  img.at(0, 1)[0] = 20;
  const Image f = img.flipped_vertically();
  EXPECT_EQ(f.at(0, 0)[0], 20);
  EXPECT_EQ(f.at(0, 1)[0], 10);
}

// glGenerateMipmap's 2×2 box filter, rounded half up, worked out by hand on a 4×2 gray image:
// level 1 averages each 2×2 block, level 2 (1×1) the 2×1 level clamped at the edge.
TEST(Image, MipChainAveragesTwoByTwoBlocksDownToOnePixel) {
  Image base(4, 2, 1);
  const int values[2][4] = {{0, 10, 200, 201}, {3, 4, 255, 255}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) base.at(x, y)[0] = static_cast<std::uint8_t>(values[y][x]);
  const auto chain = mip_chain(base);
  ASSERT_EQ(chain.size(), 3u);
  EXPECT_EQ(chain[1].width, 2);
  EXPECT_EQ(chain[1].height, 1);
  EXPECT_EQ(chain[1].at(0, 0)[0], 4);    // (0 + 10 + 3 + 4) / 4 = 4.25
  EXPECT_EQ(chain[1].at(1, 0)[0], 228);  // (200 + 201 + 255 + 255) / 4 = 227.75
  EXPECT_EQ(chain[2].width, 1);
  EXPECT_EQ(chain[2].at(0, 0)[0], 116);  // (4 + 228 + 4 + 228) / 4 = 116
}

TEST(Ppm, ReadsAsciiAndBinaryWithComments) {
  const auto p3 = temp_path("a.ppm");
  write_raw(p3, "P3\n# a comment\n2 1\n255\n255 0 0   0 128 255\n");
  const Image a = read_image(p3);
  ASSERT_EQ(a.width, 2);
  EXPECT_EQ(a.pixels, (std::vector<std::uint8_t>{255, 0, 0, 0, 128, 255}));
  const auto p6 = temp_path("b.ppm");
  write_raw(p6, std::string("P6 1 1 15\n\x0f\x00\x05", 13));
  const Image b = read_image(p6);
  EXPECT_EQ(b.pixels, (std::vector<std::uint8_t>{255, 0, 85}));  // scaled from maxval 15
  std::filesystem::remove(p3);
  std::filesystem::remove(p6);
}

TEST(Ppm, RefusesBrokenFilesWithLineNumbers) {
  const auto path = temp_path("bad.ppm");
  write_raw(path, "P3\n2 2\n255\n1 2 3\n4 5 6\n300 0 0\n");
  try {
    read_image(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6) << e.what();
  }
  write_raw(path, "P6 100000 100000 255\n");
  EXPECT_THROW(read_image(path), InputError);  // size refused before any allocation
  write_raw(path, "P6 4 4 255\nabc");
  EXPECT_THROW(read_image(path), InputError);  // truncated
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cglab
