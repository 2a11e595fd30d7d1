// Test helpers shared by the `cglab raster` command-line tests (render and trace): running the
// built cglab as a separate process, a scratch output path, and frame-buffer pixels of a PNG.
#pragma once

#include <unistd.h>

#include <array>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/image.h"
#include "support/run_command.h"

namespace cglab::raster::testing {

struct Result {
  int status;
  std::string output;  // stdout and stderr together
};

inline Result run(const std::string& arguments) {
  const auto r = cglab::testing::run_cglab(arguments, ::testing::TempDir() + "raster_cli");
  return {r.status, r.out + r.err};
}

inline std::string output_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab-raster-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Frame-buffer pixel (x, y from the bottom) of a PNG whose row 0 is the top row.
inline std::array<int, 3> pixel(const Image& image, int x, int y) {
  const std::uint8_t* p = image.at(x, image.height - 1 - y);
  return {p[0], p[1], p[2]};
}

}  // namespace cglab::raster::testing
