// Texture loading at its limits (docs/hardening.md): headers that claim far more pixels
// than the file can hold are refused before anything that size is allocated, formats other than
// PNG and PPM are refused rather than guessed, and a legitimate, extremely well compressed PNG is
// still read.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/image.h"

namespace cglab {
namespace {

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cglab-robustness-" + std::to_string(getpid()) + "-" + name))
      .string();
}

void write_raw(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The message of the InputError read_image throws for `bytes`.
std::string refusal(const std::string& bytes) {
  const std::string path = scratch("refused");
  write_raw(path, bytes);
  try {
    read_image(path);
  } catch (const InputError& e) {
    std::remove(path.c_str());
    EXPECT_EQ(e.file(), path);
    return e.message();
  }
  std::remove(path.c_str());
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(RobustnessImages, TinyFilesClaimingHugeImagesAreRefusedAsTruncated) {
  // A PNG: signature, IHDR of 16384 x 16384 RGBA (CRCs are not what stb_image checks first), and
  // a few bytes of zlib data.
  const std::string ihdr("\x00\x00\x00\x0dIHDR\x00\x00\x40\x00\x00\x00\x40\x00\x08\x06\x00\x00\x00\x00\x00\x00\x00",
                         25);
  const std::string idat("\x00\x00\x00\x08IDAT\x78\x9c\x63\x00\x00\x00\x01\x00\x00\x00\x00\x00", 20);
  EXPECT_NE(refusal(std::string("\x89PNG\r\n\x1a\n", 8) + ihdr + idat).find("truncated"), std::string::npos);
  // A 2 x 2 PNG whose IDAT chunk claims 1.9 GB (stb_image would reserve that much first).
  const std::string small_ihdr(
      "\x00\x00\x00\x0dIHDR\x00\x00\x00\x02\x00\x00\x00\x02\x08\x06\x00\x00\x00\x00\x00\x00\x00", 25);
  const std::string huge_idat("\x72\xb6\x00\x1aIDAT\x78\x9c\x63\x60\x60\x00\x00\x00\x00", 17);
  EXPECT_NE(refusal(std::string("\x89PNG\r\n\x1a\n", 8) + small_ihdr + huge_idat).find("truncated"), std::string::npos);
  EXPECT_NE(refusal("P6 16384 16384 255\n\x01\x02\x03").find("truncated"), std::string::npos);
  EXPECT_NE(refusal("P3 16384 16384 255\n1 2 3\n").find("truncated"), std::string::npos);
}

TEST(RobustnessImages, OnlyPngAndPpmAreRead) {
  EXPECT_NE(refusal("BM\x46\x00\x00\x00\x00\x00\x00\x00\x36\x00\x00\x00\x28\x00\x00\x00").find("not a PNG or PPM"),
            std::string::npos);
  EXPECT_NE(
      refusal(std::string("\x00\x00\x02\x00\x00\x00\x00\x00\x00\x00\x00\x00\x01\x00\x01\x00\x18\x00\x10\x20\x30", 21))
          .find("not a PNG or PPM"),
      std::string::npos);  // a valid 1x1 TGA: stb_image would read it, and so almost any bytes
  EXPECT_NE(refusal("P5 1 1 255\n\x07").find("not a PNG or PPM"), std::string::npos);
  EXPECT_NE(refusal("").find("not a PNG or PPM"), std::string::npos);
}

TEST(RobustnessImages, HighlyCompressedLegitimatePngIsRead) {
  Image flat(4096, 1024, 3);  // all black: deflate's best case
  const std::string path = scratch("flat.png");
  write_png(path, flat);
  const auto bytes = std::filesystem::file_size(path);
  EXPECT_LT(bytes * 50, flat.pixels.size()) << "not a strongly compressed test file";
  const Image back = read_image(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.width, 4096);
  EXPECT_EQ(back.height, 1024);
  EXPECT_EQ(back.pixels, flat.pixels);
}

}  // namespace
}  // namespace cglab
