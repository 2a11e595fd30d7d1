// VideoEncoder against an independent decode: the MP4 and GIF files it writes are decoded again by
// ffmpeg into raw frames and compared with the frames that went in (MP4 within H.264's loss, GIF
// exactly for frames of few colours), frame count included; the same frames give the same bytes.
#include "video/video_encoder.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/decoded_video.h"

namespace cglab {
namespace {

using cglab::testing::block_psnr;
using cglab::testing::decode_video;
using cglab::testing::have_ffmpeg;

// A square that moves one pixel right per frame over a horizontal colour ramp of few colours.
Image test_frame(int width, int height, int index, int channels = 3) {
  Image image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.at(x, y);
      const bool square = x >= 4 + index && x < 20 + index && y >= 8 && y < 24;
      p[0] = square ? 250 : static_cast<std::uint8_t>(40 * (x * 4 / width));
      p[1] = square ? 220 : 30;
      p[2] = square ? 20 : static_cast<std::uint8_t>(200 - 40 * (y * 4 / height));
      if (channels == 4) p[3] = 255;
    }
  return image;
}

std::string temporary_path(const std::string& name) {
  return ::testing::TempDir() + "cglab-video-" + std::to_string(getpid()) + "-" + name;
}

void write_file(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string encode(VideoFormat format, int width, int height, int count, int channels = 3) {
  VideoEncoder encoder(format, width, height, 30);
  for (int i = 0; i < count; ++i) encoder.add_frame(test_frame(width, height, i, channels));
  EXPECT_EQ(encoder.frame_count(), count);
  return encoder.finish();
}

TEST(VideoEncoder, FormatFollowsTheExtension) {
  EXPECT_EQ(video_format_of("out.mp4"), VideoFormat::mp4);
  EXPECT_EQ(video_format_of("a.b/OUT.GIF"), VideoFormat::gif);
  EXPECT_THROW(video_format_of("out.png"), Error);
  EXPECT_THROW(video_format_of("mp4"), Error);
  EXPECT_THROW(video_format_of("dir.mp4/out"), Error);
}

TEST(VideoEncoder, Mp4DecodesToTheFramesWithinEncodingLoss) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const int width = 64, height = 48, count = 12;
  const std::string path = temporary_path("a.mp4");
  write_file(path, encode(VideoFormat::mp4, width, height, count, 4));
  const auto frames = decode_video(path, width, height);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const Image expected = test_frame(width, height, i);
    const double psnr = block_psnr(frames[i], expected.pixels, width, height);
    EXPECT_GT(psnr, 30.0) << "frame " << i;
  }
  unlink(path.c_str());
}

TEST(VideoEncoder, Mp4OfAnOddSizeKeepsItsPixels) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string path = temporary_path("odd.mp4");
  write_file(path, encode(VideoFormat::mp4, 63, 47, 3));
  const auto frames = decode_video(path, 64, 48);  // padded to even sides
  ASSERT_EQ(frames.size(), 3u);
  const Image expected = test_frame(63, 47, 2);
  // The square's centre keeps its colour in the padded frame.
  const std::uint8_t* decoded = &frames[2][(16 * 64 + 14) * 3];
  EXPECT_NEAR(decoded[0], expected.at(14, 16)[0], 6);
  EXPECT_NEAR(decoded[1], expected.at(14, 16)[1], 6);
  EXPECT_NEAR(decoded[2], expected.at(14, 16)[2], 6);
  unlink(path.c_str());
}

TEST(VideoEncoder, GifDecodesToTheSameFrames) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const int width = 40, height = 32, count = 5;
  const std::string path = temporary_path("a.gif");
  const std::string bytes = encode(VideoFormat::gif, width, height, count);
  ASSERT_EQ(bytes.substr(0, 6), "GIF89a");
  write_file(path, bytes);
  const auto frames = decode_video(path, width, height);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) EXPECT_EQ(frames[i], test_frame(width, height, i).pixels) << "frame " << i;
  unlink(path.c_str());
}

TEST(VideoEncoder, TheSameFramesGiveTheSameFile) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  EXPECT_EQ(encode(VideoFormat::mp4, 32, 32, 4), encode(VideoFormat::mp4, 32, 32, 4));
  EXPECT_EQ(encode(VideoFormat::gif, 32, 32, 4), encode(VideoFormat::gif, 32, 32, 4));
}

TEST(VideoEncoder, AMissingEncoderSaysWhatToInstall) {
  setenv("CGLAB_FFMPEG", "/nonexistent/ffmpeg", 1);
  try {
    VideoEncoder encoder(VideoFormat::mp4, 8, 8, 30);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("install ffmpeg"), std::string::npos) << e.what();
  }
  unsetenv("CGLAB_FFMPEG");
}

TEST(VideoEncoder, AFailingEncoderIsAnErrorNotACrash) {
  setenv("CGLAB_FFMPEG", "false", 1);  // exits at once: frames meet a closed socket (no SIGPIPE)
  try {
    VideoEncoder encoder(VideoFormat::gif, 256, 256, 30);
    for (int i = 0; i < 50; ++i) encoder.add_frame(Image(256, 256, 3));
    encoder.finish();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("encoder"), std::string::npos) << e.what();
  }
  unsetenv("CGLAB_FFMPEG");
}

TEST(VideoEncoder, FramesOfAnotherSizeAreRefused) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  VideoEncoder encoder(VideoFormat::gif, 16, 16, 30);
  EXPECT_THROW(encoder.add_frame(Image(17, 16, 3)), Error);
}

}  // namespace
}  // namespace cglab
