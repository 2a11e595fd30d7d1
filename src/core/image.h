// Images in memory and on disk: RGB8/RGBA8/gray16 buffers, PNG writing (atomic) and reading
// through stb, and a PPM (P3 and P6) reader of our own with FILE:LINE errors — the spec's texture
// example ships its image as Image.ppm.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cglab {

// Pixels stored with row 0 at the top (as in PNG files). Frame buffers, which keep row 0 at the
// bottom as glDrawPixels does, convert with flipped_vertically().
struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;  // 1 (gray), 3 (RGB) or 4 (RGBA)
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, 0) {}
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * channels]; }
  const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * channels]; }
  Image flipped_vertically() const;
};

// The largest image cglab will allocate (per side); bigger sizes are refused with a message.
constexpr int kMaxImageSide = 16384;

// Written through the output writer (core/output_file.h).
void write_png(const std::string& path, const Image& image);
// 16-bit grayscale PNG (object ids); values row 0 at the top.
void write_png_gray16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& values);
// The PNG bytes, for a command that writes several outputs as one set (OutputFiles).
std::string encode_png(const Image& image);
std::string encode_png_gray16(int width, int height, const std::vector<std::uint16_t>& values);

// Reads PNG (through stb_image) or PPM P3/P6, chosen by the file's signature; anything else, and any
// malformed or oversized image, is refused with an InputError naming the file.
Image read_image(const std::string& path);
Image read_ppm(const std::string& path);
// 16-bit grayscale reading, for tests of --ids output.
std::vector<std::uint16_t> read_png_gray16(const std::string& path, int* width, int* height);

// The mip chain glGenerateMipmap builds for a power-of-two image (2×2 box filter, rounded), down to
// 1×1: the particles' billboard sprite sampled by the CPU splat layer (splat/splat_layer.h) as GL
// samples the texture it uploads.
std::vector<Image> mip_chain(const Image& base);

}  // namespace cglab
