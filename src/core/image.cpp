// PNG through stb (libstb from Debian), PPM by hand, all writes atomic (see image.h).
#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cstring>
#include <memory>
#include <string_view>

#include "core/error.h"
#include "core/input_file.h"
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
    std::memcpy(&out.pixels[static_cast<std::size_t>(height - 1 - y) * row], &pixels[static_cast<std::size_t>(y) * row],
                row);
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
    throw Error(path + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1.." + std::to_string(kMaxImageSide) + " per side)");
}

}  // namespace

std::string encode_png(const Image& image) {
  check_size("PNG", image.width, image.height);
  // stb tries all five PNG filters on every row by default; the Sub filter alone encodes rendered
  // frames 4-5x faster (40 ms instead of 185 ms at 1280x720) at about the same size.
  stbi_write_force_png_filter = 1;
  std::string out;
  const int stride = image.width * image.channels;
  if (!stbi_write_png_to_func(append_to_string, &out, image.width, image.height, image.channels, image.pixels.data(),
                              stride))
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
  put_chunk(png, "IDAT",
            std::string(reinterpret_cast<const char*>(compressed.get()), static_cast<std::size_t>(compressed_size)));
  put_chunk(png, "IEND", "");
  return png;
}

namespace {

// Buffered reading of an InputFile, for the PPM header and P3 samples (a byte at a time) and for
// P6 pixels (exactly the bytes they need, straight into the pixel buffer).
class ByteReader {
 public:
  explicit ByteReader(InputFile& file) : file_(file) {}
  // The next byte without taking it; -1 at end of file.
  int peek() {
    if (position_ == length_ && !fill()) return -1;
    return static_cast<unsigned char>(buffer_[position_]);
  }
  int get() {
    const int c = peek();
    if (c >= 0) ++position_;
    return c;
  }
  // The first `count` bytes of the file, without taking them (fewer if the file is shorter).
  std::string_view head(std::size_t count) {
    while (length_ - position_ < count && !at_end_) {
      if (position_ > 0)
        std::memmove(buffer_.data(), buffer_.data() + position_, length_ - position_), length_ -= position_,
            position_ = 0;
      const std::size_t n = file_.read_some(buffer_.data() + length_, buffer_.size() - length_);
      if (n == 0) at_end_ = true;
      length_ += n;
    }
    return {buffer_.data() + position_, std::min(count, length_ - position_)};
  }
  // Reads up to `count` bytes into `out`; returns how many (fewer only at end of file).
  std::size_t read(std::uint8_t* out, std::size_t count) {
    const std::size_t buffered = std::min(count, length_ - position_);
    std::memcpy(out, buffer_.data() + position_, buffered);
    position_ += buffered;
    return buffered + file_.read_up_to(reinterpret_cast<char*>(out) + buffered, count - buffered);
  }
  // Bytes taken so far.
  std::uint64_t offset() const { return consumed_ + position_; }

 private:
  bool fill() {
    if (at_end_) return false;
    consumed_ += length_;
    position_ = length_ = 0;
    length_ = file_.read_some(buffer_.data(), buffer_.size());
    if (length_ == 0) at_end_ = true;
    return length_ > 0;
  }
  InputFile& file_;
  std::array<char, 1 << 16> buffer_{};
  std::size_t position_ = 0, length_ = 0;
  std::uint64_t consumed_ = 0;
  bool at_end_ = false;
};

Image read_ppm_from(InputFile& file, ByteReader& in) {
  const std::string& path = file.name();
  int line = 1;
  // PPM header tokens may be separated by any whitespace and `#` comments. A token longer than any
  // number a PPM holds is cut (and then refused), so junk costs no memory.
  auto next_token = [&]() -> std::string {
    for (;;) {
      int c = in.peek();
      while (c >= 0 && std::isspace(c)) {
        if (c == '\n') ++line;
        in.get();
        c = in.peek();
      }
      if (c == '#') {
        while (c >= 0 && c != '\n') in.get(), c = in.peek();
        continue;
      }
      break;
    }
    std::string token;
    for (int c = in.peek(); c >= 0 && !std::isspace(c) && c != '#'; c = in.peek()) {
      if (token.size() < 32) token += static_cast<char>(c);
      in.get();
    }
    return token;
  };
  const std::string magic = next_token();
  if (magic != "P3" && magic != "P6")
    throw InputError(path, line, "not a PPM image (expected P3 or P6, found " + quote_token(magic.substr(0, 8)) + ")");
  auto header_int = [&](const char* what, long long lo, long long hi) {
    const std::string t = next_token();
    const auto v = parse_integer(t, lo, hi);
    if (!v)
      throw InputError(path, line,
                       std::string("expected ") + what + " (" + std::to_string(lo) + ".." + std::to_string(hi) +
                           "), found " + quote_token(t.substr(0, 16)));
    return static_cast<int>(*v);
  };
  const int width = header_int("width", 1, kMaxImageSide);
  const int height = header_int("height", 1, kMaxImageSide);
  const int maxval = header_int("maximum value", 1, 65535);
  const std::size_t count = static_cast<std::size_t>(width) * height * 3;
  // Pixels are allocated only once the file has shown it holds them (P6) or as they are read
  // (P3), so a header claiming 16384x16384 in a few bytes allocates nothing big; and only the
  // pixels are read, so bytes after them (padding, a second image) cost nothing: they are ignored.
  std::vector<std::uint8_t> pixels;
  auto scale = [maxval](unsigned v) {
    return static_cast<std::uint8_t>((v * 255u + static_cast<unsigned>(maxval) / 2) / static_cast<unsigned>(maxval));
  };
  if (magic == "P6") {
    in.get();  // the single whitespace byte after maxval
    const std::size_t bytes_per = maxval < 256 ? 1 : 2;
    const std::size_t needed = count * bytes_per;
    const auto truncated = [&] {
      return InputError(path, line, "pixel data is truncated (" + std::to_string(needed) + " bytes expected)");
    };
    if (file.size() && *file.size() < in.offset() + needed) throw truncated();
    std::vector<std::uint8_t> raw(needed);
    if (in.read(raw.data(), needed) != needed) throw truncated();
    if (bytes_per == 1) {
      pixels = std::move(raw);
      for (auto& v : pixels) {
        if (v > maxval) throw InputError(path, line, "sample exceeds the maximum value");
        v = scale(v);
      }
    } else {
      pixels.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        const unsigned v = (unsigned(raw[2 * i]) << 8) | raw[2 * i + 1];
        if (v > static_cast<unsigned>(maxval)) throw InputError(path, line, "sample exceeds the maximum value");
        pixels[i] = scale(v);
      }
    }
  } else {
    const std::uint64_t left = file.size() ? *file.size() - std::min<std::uint64_t>(*file.size(), in.offset()) : 0;
    pixels.reserve(static_cast<std::size_t>(
        std::min<std::uint64_t>(count, left / 2 + 1)));  // a sample takes a digit and a separator
    for (std::size_t i = 0; i < count; ++i) {
      const std::string t = next_token();
      if (t.empty()) throw InputError(path, line, "pixel data is truncated");
      const auto v = parse_integer(t, 0, maxval);
      if (!v)
        throw InputError(
            path, line,
            "expected a sample from 0 to " + std::to_string(maxval) + ", found " + quote_token(t.substr(0, 16)));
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

std::uint32_t read_u32(const std::string& data, std::size_t at) {
  const auto b = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(data[at + k])); };
  return (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
}

constexpr std::string_view kPngSignature = "\x89PNG\r\n\x1a\n";

// A whole PNG file in memory, checked before stb_image sees it (stb reserves memory for what a
// file claims before it reads what the file holds): every chunk fits the file, and the pixels the
// header claims — at their real channel count and bit depth — can come out of the IDAT bytes the
// file holds (deflate expands at most 1032:1).
std::string read_checked_png(InputFile& file, ByteReader& in) {
  const std::string& path = file.name();
  const std::uint64_t size = file.size().value_or(0);
  if (size > static_cast<std::uint64_t>(INT_MAX))
    throw InputError(path, 0, "PNG file is too large (" + std::to_string(size) + " bytes)");
  std::string data(static_cast<std::size_t>(size), '\0');
  const std::size_t got = in.read(reinterpret_cast<std::uint8_t*>(data.data()), data.size());
  data.resize(got);
  if (data.size() < 8 + 25 || data.compare(12, 4, "IHDR") != 0 || read_u32(data, 8) != 13)
    throw InputError(path, 0, "PNG file has no IHDR header chunk");
  std::uint64_t idat_bytes = 0;
  for (std::size_t at = 8; at + 12 <= data.size();) {
    const std::size_t length = read_u32(data, at);
    if (length > data.size() - at - 12)
      throw InputError(path, 0,
                       "PNG chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                           " bytes; the file is truncated");
    if (data.compare(at + 4, 4, "IDAT") == 0) idat_bytes += length;
    if (data.compare(at + 4, 4, "IEND") == 0) break;
    at += 12 + length;
  }
  const std::uint32_t w = read_u32(data, 16), h = read_u32(data, 20);
  const unsigned depth = static_cast<unsigned char>(data[24]), color_type = static_cast<unsigned char>(data[25]);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError(path, 0,
                     "image size " + std::to_string(w) + "x" + std::to_string(h) + " is out of range (1.." +
                         std::to_string(kMaxImageSide) + " per side)");
  const unsigned channels = color_type == 2 ? 3 : color_type == 4 ? 2 : color_type == 6 ? 4 : 1;  // 0 gray, 3 palette
  const std::uint64_t bits = std::uint64_t(w) * h * channels * std::max(1u, std::min(depth, 16u));
  const std::uint64_t least_raw_bytes = (bits + 7) / 8;
  if (least_raw_bytes > 1032 * idat_bytes + 1024)
    throw InputError(path, 0,
                     "image data is truncated (" + std::to_string(w) + "x" + std::to_string(h) + " pixels of " +
                         std::to_string(channels * depth) + " bits need at least " + std::to_string(least_raw_bytes) +
                         " bytes; " + std::to_string(idat_bytes) + " compressed bytes give at most " +
                         std::to_string(1032 * idat_bytes + 1024) + ")");
  return data;
}

}  // namespace

Image read_ppm(const std::string& path) {
  InputFile file = InputFile::open(path);
  ByteReader in(file);
  return read_ppm_from(file, in);
}

Image read_image(const std::string& path) {
  InputFile file = InputFile::open(path);
  ByteReader in(file);
  const std::string_view magic = in.head(8);
  if (magic.size() >= 2 && magic[0] == 'P' && (magic[1] == '3' || magic[1] == '6')) return read_ppm_from(file, in);
  // Only PNG goes to stb_image: its other decoders (TGA has no signature at all) would turn any
  // stray file into a "texture" and widen what untrusted input can reach.
  if (magic != kPngSignature) throw InputError(path, 0, "not a PNG or PPM (P3/P6) image");
  const std::string data = read_checked_png(file, in);
  const auto* bytes = reinterpret_cast<const stbi_uc*>(data.data());
  const int length = static_cast<int>(data.size());
  int w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(bytes, length, &w, &h, &n))
    throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  const int channels = (n == 1 || n == 2) ? 3 : n;  // gray becomes RGB; alpha kept
  std::unique_ptr<unsigned char, decltype(&stbi_image_free)> pixels(
      stbi_load_from_memory(bytes, length, &w, &h, &n, channels), &stbi_image_free);
  if (!pixels) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  Image image(w, h, channels);
  std::memcpy(image.pixels.data(), pixels.get(), image.pixels.size());
  return image;
}

std::vector<std::uint16_t> read_png_gray16(const std::string& path, int* width, int* height) {
  InputFile file = InputFile::open(path);
  ByteReader in(file);
  if (in.head(8) != kPngSignature) throw InputError(path, 0, "not a PNG image");
  const std::string data = read_checked_png(file, in);
  int n = 0;
  std::unique_ptr<stbi_us, decltype(&stbi_image_free)> pixels(
      stbi_load_16_from_memory(reinterpret_cast<const stbi_uc*>(data.data()), static_cast<int>(data.size()), width,
                               height, &n, 1),
      &stbi_image_free);
  if (!pixels) throw InputError(path, 0, std::string("cannot read image: ") + stbi_failure_reason());
  return std::vector<std::uint16_t>(pixels.get(), pixels.get() + static_cast<std::size_t>(*width) * *height);
}

std::vector<Image> mip_chain(const Image& base) {
  std::vector<Image> chain{base};
  while (chain.back().width > 1 || chain.back().height > 1) {
    const Image& a = chain.back();
    Image b(std::max(1, a.width / 2), std::max(1, a.height / 2), a.channels);
    for (int y = 0; y < b.height; ++y)
      for (int x = 0; x < b.width; ++x)
        for (int k = 0; k < a.channels; ++k) {
          const int x0 = std::min(2 * x, a.width - 1), x1 = std::min(2 * x + 1, a.width - 1);
          const int y0 = std::min(2 * y, a.height - 1), y1 = std::min(2 * y + 1, a.height - 1);
          const int sum = a.at(x0, y0)[k] + a.at(x1, y0)[k] + a.at(x0, y1)[k] + a.at(x1, y1)[k];
          b.at(x, y)[k] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
    chain.push_back(std::move(b));
  }
  return chain;
}

}  // namespace cglab
