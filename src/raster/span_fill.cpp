// The vectorised span loop (see span_fill.h): SSE2 and AVX2 on x86-64 (every byte exactly the
// fixed-point formula, tests/raster/span_fill_test.cpp), the compiler's vectors elsewhere.
#include "raster/span_fill.h"

#if defined(__x86_64__) && defined(__SSE2__)
#include <immintrin.h>
#endif

namespace cglab::raster::span_detail {

#if defined(__x86_64__) && defined(__SSE2__)

namespace {

// A block is 16 pixels, 48 bytes, held as 12 vectors of four 32-bit values: vector k holds bytes
// 4k … 4k + 3 (byte j is channel j % 3 of pixel j / 3). Vector k + 3 is vector k four pixels on,
// the same channels, so a block is its first three vectors, each next one the one three before
// plus four pixels' steps — three vectors kept across iterations instead of twelve, which all fit
// in registers with the constants.

// The 32-bit lanes of vector k when vectors of `width` lanes hold bytes width·k, width·k + 1, …
// of a block: `per_channel` (R, G, B) of each byte's channel ...
inline void pattern_lanes(const std::int32_t per_channel[3], int width, int k, std::int32_t* lanes) {
  for (int j = 0; j < width; ++j) lanes[j] = per_channel[(width * k + j) % 3];
}

// ... and each byte's value in a block starting at pixel `first_pixel`: first + (first_pixel +
// byte / 3)·step. The same integers as adding `step` pixel by pixel: 32-bit addition is exact
// modulo 2³², and the values stay in range by span_fill.h's precondition.
inline void start_lanes(const SpanGradient& gradient, int first_pixel, int width, int k, std::int32_t* lanes) {
  for (int j = 0; j < width; ++j) {
    const int byte = width * k + j, c = byte % 3;
    lanes[j] = gradient.first[c] + (first_pixel + byte / 3) * gradient.step[c];
  }
}

// The first three vectors of the block starting at pixel `first_pixel`, and the three vectors
// that advance a vector by four pixels (its channels' steps).
inline void block_start(const SpanGradient& gradient, int first_pixel, __m128i start[3]) {
  for (int k = 0; k < 3; ++k) {
    std::int32_t lanes[4];
    start_lanes(gradient, first_pixel, 4, k, lanes);
    start[k] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes));
  }
}
void four_pixel_steps(const SpanGradient& gradient, __m128i steps[3]) {
  const std::int32_t four_steps[3] = {4 * gradient.step[0], 4 * gradient.step[1], 4 * gradient.step[2]};
  for (int k = 0; k < 3; ++k) {
    std::int32_t lanes[4];
    pattern_lanes(four_steps, 4, k, lanes);
    steps[k] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lanes));
  }
}

// Bits 16 … 23 of each value: exactly the scalar loop's uint8_t(value >> 16) (masked, so that
// the packs' saturation below never applies).
inline __m128i level_bits(__m128i value) { return _mm_and_si128(_mm_srli_epi32(value, 16), _mm_set1_epi32(0xff)); }

// Stores the block whose first vectors are `v` (48 bytes) and leaves in `v` the next block's.
inline void store_block(std::uint8_t* out, __m128i v[3], const __m128i four_pixels[3]) {
  for (int part = 0; part < 3; ++part) {  // 16 bytes from vectors 4·part … 4·part + 3
    __m128i b[4];
    for (int j = 0; j < 4; ++j) {
      const int k = (4 * part + j) % 3;
      b[j] = level_bits(v[k]);
      v[k] = _mm_add_epi32(v[k], four_pixels[k]);
    }
    const __m128i low = _mm_packs_epi32(b[0], b[1]), high = _mm_packs_epi32(b[2], b[3]);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 16 * part), _mm_packus_epi16(low, high));
  }
}

// The span in 16-pixel blocks (SSE2, every x86-64 CPU), the last pixels as the block that ends
// at the span's end: it writes again some pixels just written, with the same values, and nothing
// outside the span (count ≥ kBlock).
void fill_by_16(std::uint8_t* out, int count, const SpanGradient& gradient) {
  __m128i v[3], four_pixels[3];
  four_pixel_steps(gradient, four_pixels);
  block_start(gradient, 0, v);
  int pixel = 0;
  for (; pixel + kBlock <= count; pixel += kBlock) store_block(out + 3 * pixel, v, four_pixels);
  if (pixel < count) {
    block_start(gradient, count - kBlock, v);
    store_block(out + 3 * (count - kBlock), v, four_pixels);
  }
}

// AVX2: 32 pixels (96 bytes) per iteration. Vector m holds bytes 8m … 8m + 7 of the 96 and vector
// m + 3 is vector m eight pixels on; the packs work within 128-bit halves, so each 32 bytes come
// out with their 4-byte groups in the order 0 2 4 6 1 3 5 7, which one permutation puts back.
// Writes the span's whole 32-pixel blocks and returns how many pixels that was.
__attribute__((target("avx2"))) int fill_blocks_by_32(std::uint8_t* out, int count, const SpanGradient& gradient) {
  const std::int32_t eight_steps[3] = {8 * gradient.step[0], 8 * gradient.step[1], 8 * gradient.step[2]};
  __m256i v[3], eight_pixels[3];
  for (int k = 0; k < 3; ++k) {
    std::int32_t lanes[8];
    start_lanes(gradient, 0, 8, k, lanes);
    v[k] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lanes));
    pattern_lanes(eight_steps, 8, k, lanes);
    eight_pixels[k] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(lanes));
  }
  const __m256i low_byte = _mm256_set1_epi32(0xff), order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  int pixel = 0;
  for (; pixel + 32 <= count; pixel += 32)
    for (int part = 0; part < 3; ++part) {  // 32 bytes from vectors 4·part … 4·part + 3
      __m256i b[4];
      for (int j = 0; j < 4; ++j) {
        const int k = (4 * part + j) % 3;
        b[j] = _mm256_and_si256(_mm256_srli_epi32(v[k], 16), low_byte);
        v[k] = _mm256_add_epi32(v[k], eight_pixels[k]);
      }
      const __m256i bytes = _mm256_packus_epi16(_mm256_packs_epi32(b[0], b[1]), _mm256_packs_epi32(b[2], b[3]));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 3 * pixel + 32 * part),
                          _mm256_permutevar8x32_epi32(bytes, order));
    }
  return pixel;
}

bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

}  // namespace

void fill_long_span(std::uint8_t* out, int count, const SpanGradient& gradient) {
  if (count < 32 || !cpu_has_avx2()) return fill_by_16(out, count, gradient);
  if (fill_blocks_by_32(out, count, gradient) < count) {
    // As in fill_by_16: the last pixels as the block that ends at the span's end.
    const int first = count - 32;
    fill_blocks_by_32(out + 3 * first, 32, {gradient.first + first * gradient.step, gradient.step});
  }
}

#else

void fill_long_span(std::uint8_t* out, int count, const SpanGradient& gradient) {
  // Byte j of a block belongs to channel j % 3 of pixel j / 3: one accumulator per byte, all
  // advanced by kBlock steps per iteration — independent lanes the compiler packs into vectors.
  std::int32_t value[3 * kBlock], advance[3 * kBlock];
  for (int i = 0; i < kBlock; ++i)
    for (int c = 0; c < 3; ++c) {
      value[3 * i + c] = gradient.first[c] + i * gradient.step[c];
      advance[3 * i + c] = kBlock * gradient.step[c];
    }
  for (; count >= kBlock; count -= kBlock, out += 3 * kBlock)
    for (int j = 0; j < 3 * kBlock; ++j) {
      out[j] = static_cast<std::uint8_t>(value[j] >> 16);
      value[j] += advance[j];
    }
  for (int j = 0; j < 3 * count; ++j) out[j] = static_cast<std::uint8_t>(value[j] >> 16);
}

#endif

}  // namespace cglab::raster::span_detail
