// The simulated frame buffer (see frame_buffer.h).
#include "raster/frame_buffer.h"

#include <cstring>
#include <string>

#include "core/error.h"

namespace cglab::raster {

FrameBuffer::FrameBuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error("frame buffer size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                std::to_string(kMaxImageSide));
  pixels_.assign(static_cast<std::size_t>(width) * height * 3, 0);
}

Rgb8 FrameBuffer::pixel(int x, int y) const {
  const std::uint8_t* p = row(y) + static_cast<std::size_t>(x) * 3;
  return {p[0], p[1], p[2]};
}

void FrameBuffer::set_pixel(int x, int y, Rgb8 color) {
  std::memcpy(row(y) + static_cast<std::size_t>(x) * 3, color.data(), 3);
}

void FrameBuffer::clear(Rgb8 color) {
  for (std::size_t i = 0; i < pixels_.size(); i += 3) std::memcpy(&pixels_[i], color.data(), 3);
}

Image FrameBuffer::to_image() const {
  Image bottom_up(width_, height_, 3);
  bottom_up.pixels = pixels_;
  return bottom_up.flipped_vertically();
}

}  // namespace cglab::raster
