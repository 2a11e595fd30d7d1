// PNG through stb (libstb from Debian), PPM by hand, all writes atomic (see image.h).
#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <memory>

#include "core/error.h"
#include "core/output_file.h"
#include "core/text_input.h"

// Exported by Debian's libstb but declared in stb_image_write.h only inside its implementation.
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);
extern "C" int stbi_write_force_png_filter;

namespace cglab {

Image Image::flipped_vertically() const {
  Image out(width, height, channels);
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  for (int y = 0; y < height; ++y)
    std::memcpy(&out.pixels[static_cast<std::size_t>(height - 1 - y) * row], &pixels[static_cast<std::size_t>(y) * row], row);
  return out;
}

namespace {

void append_to_string(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xFF));
}

void put_chunk(std::string& out, const char type[4], const std::string& body) {
  put_u32(out, static_cast<std::uint32_t>(body.size()));
  std::string typed(type, 4);
  typed += body;
  out += typed;
  put_u32(out, crc32(reinterpret_cast<const std::uint8_t*>(typed.data()), typed.size()));
}

void check_size(const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error(path + ": image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1.." +
                std::to_string(kMaxImageSide) + " per side)");
}

}  // namespace

std::string encode_png(const Image& image) {
  check_size("PNG", image.width, image.height);
  // stb tries all five PNG filters on every row by default; the Sub filter alone encodes rendered
  // frames 4-5x faster (40 ms instead of 185 ms at 1280x720) at about the same size.
  stbi_write_force_png_filter = 1;
  std::string out;
  const int stride = image.width * image.channels;
  if (!stbi_write_png_to_func(append_to_string, &out, image.width, image.height, image.channels, image.pixels.data(), stride))
    throw Error("PNG encoding failed");
  return out;
}

void write_png(const std::string& path, const Image& image) {
  check_size(path, image.width, image.height);
  write_output_file(path, encode_png(image));
}

void write_png_gray16(const std::string& path, int width, int height, const std::vector<std::uint16_t>& values) {
  check_size(path, width, height);
  write_output_file(path, encode_png_gray16(width, height, values));
}

// stb_image_write has no 16-bit PNG; the format is simple enough to write here with stb's deflate.
std::string encode_png_gray16(int width, int height, const std::vector<std::uint16_t>& values) {
  check_size("16-bit PNG", width, height);
  std::vector<std::uint8_t> raw;
  raw.reserve(static_cast<std::size_t>(height) * (1 + 2 * static_cast<std::size_t>(width)));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < width; ++x) {
      const std::uint16_t v = values[static_cast<std::size_t>(y) * width + x];
      raw.push_back(static_cast<std::uint8_t>(v >> 8));
      raw.push_back(static_cast<std::uint8_t>(v & 0xFF));
    }
  }
  int compressed_size = 0;
  std::unique_ptr<unsigned char, decltype(&free)> compressed(
      stbi_zlib_compress(raw.data(), static_cast<int>(raw.size()), &compressed_size, 8), &free);
  if (!compressed) throw Error("16-bit PNG compression failed");
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(width));
  put_u32(header, static_cast<std::uint32_t>(height));
  header += std::string("\x10\x00\x00\x00\x00", 5);  // bit depth 16, gray, deflate, no filter, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", std::string(reinterpret_cast<const char*>(compressed.get()), static_cast<std::size_t>(compressed_size)));
  put_chunk(png, "IEND", "");
  return png;
}

Image read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open image");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  int line = 1;
  // PPM header tokens may be separated by any whitespace and `#` comments.
  auto next_token = [&]() -> std::string {
    for (;;) {
      while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) {
        if (data[pos] == '\n') ++line;
        ++pos;
      }
      if (pos < data.size() && data[pos] == '#') {
        while (pos < data.size() && data[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    const std::size_t start = pos;
    while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos])) && data[pos] != '#') ++pos;
    return data.substr(start, pos - start);
  };
  const std::string magic = next_token();
  if (magic != "P3" && magic != "P6") throw InputError(path, line, "not a PPM image (expected P3 or P6, found '" + magic.substr(0, 8) + "')");
  auto header_int = [&](const char* what, long long lo, long long hi) {
    const std::string t = next_token();
    const auto v = parse_integer(t, lo, hi);
    if (!v) throw InputError(path, line, std::string("expected ") + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) + "), found '" + t.substr(0, 16) + "'");
    return static_cast<int>(*v);
  };
  const int width = header_int("width", 1, kMaxImageSide);
  const int height = header_int("height", 1, kMaxImageSide);
  const int maxval = header_int("maximum value", 1, 65535);
  const std::size_t count = static_cast<std::size_t>(width) * height * 3;
  // Pixels are allocated only once the file has shown it holds them (P6) or as they are read
  // (P3), so a header claiming 16384x16384 in a few bytes allocates nothing big.
  std::vector<std::uint8_t> pixels;
  auto scale = [maxval](unsigned v) { return static_cast<std::uint8_t>((v * 255u + static_cast<unsigned>(maxval) / 2) / static_cast<unsigned>(maxval)); };
  if (magic == "P6") {
    ++pos;  // the single whitespace byte after maxval
    const std::size_t bytes_per = maxval < 256 ? 1 : 2;
    if (data.size() < pos + count * bytes_per) throw InputError(path, line, "pixel data is truncated (" + std::to_string(count * bytes_per) + " bytes expected)");
    pixels.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      unsigned v = static_cast<std::uint8_t>(data[pos + i * bytes_per]);
      if (bytes_per == 2) v = (v << 8) | static_cast<std::uint8_t>(data[pos + i * 2 + 1]);
      if (v > static_cast<unsigned>(maxval)) throw InputError(path, line, "sample exceeds the maximum value");
      pixels[i] = scale(v);
    }
  } else {
    pixels.reserve(std::min(count, data.size() / 2 + 1));  // a sample takes a digit and a separator
    for (std::size_t i = 0; i < count; ++i) {
      const std::string t = next_token();
      if (t.empty()) throw InputError(path, line, "pixel data is truncated");
      const auto v = parse_integer(t, 0, maxval);
      if (!v) throw InputError(path, line, "expected a sample from 0 to " + std::to_string(maxval) + ", found '" + t.substr(0, 16) + "'");
      pixels.push_back(scale(static_cast<unsigned>(*v)));
    }
  }
  Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.pixels = std::move(pixels);
  return image;
}

Image read_image(const std::string& path) {
  bool is_png = false;
  std::size_t file_size = 0;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open image");
    char magic[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    in.read(magic, 8);
    if (magic[0] == 'P' && (magic[1] == '3' || magic[1] == '6')) return read_ppm(path);
    is_png = std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0;
    in.clear();
    in.seekg(0, std::ios::end);
    file_size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
    // stb_image reserves memory for a chunk's claimed length before reading it: walk the chunks
    // first and refuse one that claims more bytes than the file holds.
    for (std::size_t at = 8; is_png && at + 12 <= file_size;) {
      unsigned char header[8];
      in.seekg(static_cast<std::streamoff>(at));
      in.read(reinterpret_cast<char*>(header), 8);
      const std::size_t length = (std::size_t(header[0]) << 24) | (std::size_t(header[1]) << 16) | (std::size_t(header[2]) << 8) | header[3];
      if (!in || length > file_size - at - 12)
        throw InputError(path, 0, "PNG chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) + " bytes; the file is truncated");
      if (std::memcmp(header + 4, "IEND", 4) == 0) break;
      at += 12 + length;
    }
  }
  // Only PNG goes to stb_image: its other decoders (TGA has no signature at all) would turn any
  // stray file into a "texture" and widen what untrusted input can reach.
  if (!is_png) throw InputError(path, 0, "not a PNG or PPM (P3/P6) image");
  int w = 0, h = 0, n = 0;
  if (!stbi_info(path.c_str(), &w, &h, &n)) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError(path, 0, "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range (1.." + std::to_string(kMaxImageSide) + " per side)");
  // stb_image allocates the whole decoded image before it inflates the pixel data, so a few bytes
  // claiming 16384x16384 would cost a gigabyte. Deflate compresses at most 1032:1 and a PNG row
  // holds at least a filter byte and one bit per pixel: a file too small for that is refused first.
  const std::size_t least_raw_bytes = static_cast<std::size_t>(h) * (1 + (static_cast<std::size_t>(w) + 7) / 8);
  if (least_raw_bytes > 1032 * file_size + 1024)
    throw InputError(path, 0, "image data is truncated (" + std::to_string(w) + "x" + std::to_string(h) + " pixels in " + std::to_string(file_size) + " bytes)");
  const int channels = (n == 1 || n == 2) ? 3 : n;  // gray becomes RGB; alpha kept
  std::unique_ptr<unsigned char, decltype(&stbi_image_free)> data(stbi_load(path.c_str(), &w, &h, &n, channels), &stbi_image_free);
  if (!data) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  Image image(w, h, channels);
  std::memcpy(image.pixels.data(), data.get(), image.pixels.size());
  return image;
}

std::vector<std::uint16_t> read_png_gray16(const std::string& path, int* width, int* height) {
  int n = 0;
  std::unique_ptr<stbi_us, decltype(&stbi_image_free)> data(stbi_load_16(path.c_str(), width, height, &n, 1), &stbi_image_free);
  if (!data) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  return std::vector<std::uint16_t>(data.get(), data.get() + static_cast<std::size_t>(*width) * *height);
}

}  // namespace cglab
