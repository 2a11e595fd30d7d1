// `cglab shot LAB --video`: the video of a flight replay holds, frame for frame, the pictures that
// `shot --frames K -o` writes for K = 1 … N (decoded again by ffmpeg; MP4 within H.264's loss, GIF
// within its palette), and --fps makes each frame advance the lab 1/F s.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <utility>

#include "core/image.h"
#include "support/decoded_video.h"
#include "support/run_command.h"

namespace cglab {
namespace {

using testing::block_psnr;
using testing::decode_video;
using testing::run_cglab;

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "cglab-video-cli-" + std::to_string(getpid()) + "-" + name;
}

// A recorded flight session: the red helicopter flies forward and turns while its parts animate.
// Its events before frame `frames` (a replay may hold no event past the frames a run draws); the
// whole session ends at frame 11.
std::string flight_replay(int frames = 12) {
  const std::string path = scratch("flight-" + std::to_string(frames) + ".replay");
  const std::pair<int, const char*> events[] = {{0, "action heli0.forward+"}, {2, "action heli0.yaw+"},
                                                {4, "action heli0.forward+"}, {6, "action camera.azimuth+"},
                                                {9, "action heli0.pitch+"},   {11, "end"}};
  std::string text;
  for (const auto& [frame, event] : events)
    if (frame < frames) text += std::to_string(frame) + " " + event + "\n";
  testing::write_whole_file(path, text);
  return path;
}

TEST(ShotVideo, Mp4FramesAreTheShotsOfTheSameFrames) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string replay = flight_replay(), video = scratch("a.mp4");
  const auto result = run_cglab("shot flight --size 160x120 --replay '" + replay + "' --video '" + video + "'",
                                scratch("run"), "EGL_PLATFORM=surfaceless");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto frames = decode_video(video, 160, 120);
  ASSERT_EQ(frames.size(), 12u);  // through the recording's last frame
  for (int k = 1; k <= 12; ++k) {
    const std::string png = scratch("frame.png");
    const auto shot = run_cglab("shot flight --size 160x120 --replay '" + flight_replay(k) + "' --frames " +
                                    std::to_string(k) + " -o '" + png + "'",
                                scratch("run"), "EGL_PLATFORM=surfaceless");
    ASSERT_EQ(shot.status, 0) << shot.err;
    Image image = read_image(png);
    ASSERT_EQ(image.channels, 3);
    EXPECT_GT(block_psnr(frames[static_cast<std::size_t>(k - 1)], image.pixels, 160, 120), 30.0) << "frame " << k;
    unlink(png.c_str());
  }
  unlink(video.c_str());
}

TEST(ShotVideo, GifLastFrameIsThePictureOfTheRun) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string gif = scratch("b.gif"), png = scratch("b.png");
  const auto result = run_cglab("shot particles --size 120x90 --frames 8 --video '" + gif + "' -o '" + png + "'",
                                scratch("run"), "EGL_PLATFORM=surfaceless");
  ASSERT_EQ(result.status, 0) << result.err;
  ASSERT_EQ(testing::read_whole_file(gif).substr(0, 6), "GIF89a");
  const auto frames = decode_video(gif, 120, 90);
  ASSERT_EQ(frames.size(), 8u);
  Image image = read_image(png);
  EXPECT_GT(block_psnr(frames.back(), image.pixels, 120, 90), 28.0);
  unlink(gif.c_str());
  unlink(png.c_str());
}

TEST(ShotVideo, FpsStepsTheLabByOneOverF) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  // 10 frames at 30 fps advance the lab as far as 20 frames at 60 fps: the same last picture.
  const std::string a = scratch("c.png"), b = scratch("d.png"), video = scratch("c.mp4");
  ASSERT_EQ(run_cglab("shot flight --size 96x72 --frames 10 --fps 30 --video '" + video + "' -o '" + a + "'",
                      scratch("run"), "EGL_PLATFORM=surfaceless")
                .status,
            0);
  ASSERT_EQ(run_cglab("shot flight --size 96x72 --frames 20 -o '" + b + "'", scratch("run"), "EGL_PLATFORM=surfaceless")
                .status,
            0);
  EXPECT_EQ(read_image(a).pixels, read_image(b).pixels);
  unlink(a.c_str());
  unlink(b.c_str());
  unlink(video.c_str());
}

TEST(ShotVideo, UsageErrors) {
  EXPECT_EQ(run_cglab("shot flight --fps 30 -o x.png", scratch("run")).status, 2);
  EXPECT_EQ(run_cglab("shot flight --frames 2", scratch("run")).status, 2);  // neither -o nor --video
  const auto wrong = run_cglab("shot flight --frames 2 --video '" + scratch("x.avi") + "'", scratch("run"),
                               "EGL_PLATFORM=surfaceless");
  EXPECT_NE(wrong.status, 0);
  EXPECT_NE(wrong.err.find(".mp4 or .gif"), std::string::npos) << wrong.err;
}

}  // namespace
}  // namespace cglab
