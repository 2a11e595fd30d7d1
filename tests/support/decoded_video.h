// Test helper: a video file decoded again by ffmpeg into raw RGB frames (an independent decoder
// for what cglab's VideoEncoder wrote), and the comparison H.264 4:2:0 allows.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace cglab::testing {

inline bool have_ffmpeg() { return std::system("ffmpeg -version >/dev/null 2>&1") == 0; }

// Every frame of the video at `path`, as RGB24 rows top first, width × height.
inline std::vector<std::vector<std::uint8_t>> decode_video(const std::string& path, int width, int height) {
  const std::string command = "ffmpeg -v error -i '" + path + "' -vsync passthrough -f rawvideo -pix_fmt rgb24 -";
  FILE* pipe = popen(command.c_str(), "r");
  std::vector<std::vector<std::uint8_t>> frames;
  const std::size_t size = static_cast<std::size_t>(width) * height * 3;
  std::vector<std::uint8_t> frame(size);
  while (pipe && std::fread(frame.data(), 1, size, pipe) == size) frames.push_back(frame);
  if (pipe) pclose(pipe);
  return frames;
}

// The peak signal-to-noise ratio (dB) of 2×2 block means of two RGB24 images: 4:2:0 H.264 keeps
// colour at half resolution, so this is the fidelity the format promises.
inline double block_psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                         int height) {
  double squared = 0;
  int samples = 0;
  for (int y = 0; y + 1 < height; y += 2)
    for (int x = 0; x + 1 < width; x += 2)
      for (int c = 0; c < 3; ++c) {
        double difference = 0;
        for (int k = 0; k < 4; ++k) {
          const std::size_t at = (static_cast<std::size_t>(y + k / 2) * width + x + k % 2) * 3 + c;
          difference += static_cast<double>(a[at]) - static_cast<double>(b[at]);
        }
        squared += difference * difference / 16;
        ++samples;
      }
  if (squared == 0) return 99.0;
  return 10 * std::log10(255.0 * 255.0 / (squared / samples));
}

}  // namespace cglab::testing
