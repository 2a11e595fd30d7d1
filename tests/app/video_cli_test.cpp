// `cglab shot LAB --video`: the video of a flight replay holds, frame for frame, the pictures that
// `shot --frames K -o` writes for K = 1 … N (decoded again by ffmpeg; MP4 within H.264's loss, GIF
// within its palette), and --fps makes each frame advance the lab 1/F s.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "core/image.h"
#include "support/decoded_video.h"
#include "support/run_command.h"
#include "support/sanitized_build.h"

namespace cglab {
namespace {

using testing::block_psnr;
using testing::decode_video;
using testing::run_cglab;

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "cglab-video-cli-" + std::to_string(getpid()) + "-" + name;
}

// The frames of the flight session compared: 120 as a student hands in, fewer under a sanitizer
// (each `shot` then takes seconds).
constexpr int kSessionFrames = testing::kSanitizedBuild ? 24 : 120;

// A recorded flight session of `session` frames: the red helicopter flies forward, turns and
// climbs while its parts animate and the camera orbits. Its events before frame `frames` (a replay
// may hold no event past the frames a run draws); the whole session ends at its last frame.
std::string flight_replay(int frames, int session) {
  const std::string path = scratch("flight-" + std::to_string(frames) + ".replay");
  const char* actions[] = {"heli0.forward+", "heli0.yaw+", "heli0.forward+", "camera.azimuth+", "heli0.pitch+"};
  std::string text;
  for (int frame = 0, k = 0; frame < session - 1; frame += 2 + k % 3, ++k)
    if (frame < frames) text += std::to_string(frame) + " action " + actions[k % 5] + "\n";
  if (session - 1 < frames) text += std::to_string(session - 1) + " end\n";
  testing::write_whole_file(path, text);
  return path;
}

TEST(ShotVideo, Mp4FramesAreTheShotsOfTheSameFrames) {
  if (!testing::have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed";
  constexpr int width = 96, height = 72, session = kSessionFrames;
  const std::string video = scratch("a.mp4");
  const auto result =
      run_cglab("shot flight --size 96x72 --replay '" + flight_replay(session, session) + "' --video '" + video + "'",
                scratch("run"), "EGL_PLATFORM=surfaceless");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto frames = decode_video(video, width, height);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(session));  // through the recording's last frame
  // Frame k's own picture, from its own run, two runs at a time.
  std::vector<std::vector<std::uint8_t>> shots(session);
  std::vector<std::string> failures(session);
  const auto shoot = [&](int first) {
    for (int k = first; k <= session; k += 2) {
      const std::string png = scratch("frame-" + std::to_string(k) + ".png");
      const auto shot = run_cglab("shot flight --size 96x72 --replay '" + flight_replay(k, session) + "' --frames " +
                                      std::to_string(k) + " -q -o '" + png + "'",
                                  scratch("run"), "EGL_PLATFORM=surfaceless");
      if (shot.status != 0) {
        failures[static_cast<std::size_t>(k - 1)] = shot.err;
        continue;
      }
      shots[static_cast<std::size_t>(k - 1)] = read_image(png).pixels;
      unlink(png.c_str());
    }
  };
  std::thread odd(shoot, 1);
  shoot(2);
  odd.join();
  for (int k = 1; k <= session; ++k) {
    const std::size_t i = static_cast<std::size_t>(k - 1);
    ASSERT_EQ(failures[i], "") << "frame " << k;
    ASSERT_EQ(shots[i].size(), frames[i].size()) << "frame " << k;
    const double own = block_psnr(frames[i], shots[i], width, height);
    EXPECT_GT(own, 30.0) << "frame " << k;
    // And no other frame's: a video one frame early or late would match its neighbour better.
    for (const std::size_t j : {i - 1, i + 1}) {
      if (j < shots.size() && shots[j] != shots[i]) {
        EXPECT_GT(own, block_psnr(frames[i], shots[j], width, height)) << "frame " << k << " against " << j + 1;
      }
    }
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
