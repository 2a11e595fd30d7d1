// The simulated frame buffer of Assignment 1: W×H pixels, 8-bit RGB, row 0 at the BOTTOM and rows
// tightly packed — exactly the memory glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, data()) reads
// with GL_UNPACK_ALIGNMENT 1. The scan converter draws only by setting bytes here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace cglab::raster {

using Rgb8 = std::array<std::uint8_t, 3>;

class FrameBuffer {
 public:
  // Black. Throws cglab::Error unless 1 ≤ width, height ≤ kMaxImageSide.
  FrameBuffer(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Pixel (x, y): x from the left, y from the bottom; 3 bytes R, G, B.
  std::uint8_t* row(int y) { return &pixels_[static_cast<std::size_t>(y) * row_bytes()]; }
  const std::uint8_t* row(int y) const { return &pixels_[static_cast<std::size_t>(y) * row_bytes()]; }
  const std::uint8_t* data() const { return pixels_.data(); }
  std::size_t row_bytes() const { return static_cast<std::size_t>(width_) * 3; }

  Rgb8 pixel(int x, int y) const;
  void set_pixel(int x, int y, Rgb8 color);
  void clear(Rgb8 color = {0, 0, 0});

  // As an image with row 0 at the top (PNG order, docs/reference.md, "General rules").
  Image to_image() const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace cglab::raster
