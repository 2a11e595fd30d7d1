// See splat_layer.h.
#include "splat/splat_layer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "core/vector128.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__wasm_simd128__)
#include <wasm_simd128.h>  // the page (docs/reference.md, "Browser build")
#endif

namespace cglab {

namespace {

Vec4f transform(const Mat4f& m, float x, float y, float z) {
  const float* c = m.c.data();
  return {c[0] * x + c[4] * y + c[8] * z + c[12], c[1] * x + c[5] * y + c[9] * z + c[13],
          c[2] * x + c[6] * y + c[10] * z + c[14], c[3] * x + c[7] * y + c[11] * z + c[15]};
}

Vec4f lerp(const Vec4f& a, const Vec4f& b, float t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), a.w + t * (b.w - a.w)};
}

// Liang–Barsky against GL's six clip planes (−w ≤ x, y, z ≤ w): the parameter range of a → b
// inside the view volume, false when none is.
bool clip_segment(const Vec4f& a, const Vec4f& b, float* t0, float* t1) {
  const float fa[6] = {a.w + a.x, a.w - a.x, a.w + a.y, a.w - a.y, a.w + a.z, a.w - a.z};
  const float fb[6] = {b.w + b.x, b.w - b.x, b.w + b.y, b.w - b.y, b.w + b.z, b.w - b.z};
  float lo = 0, hi = 1;
  for (int k = 0; k < 6; ++k) {
    if (fa[k] < 0 && fb[k] < 0) return false;
    if (fa[k] < 0)
      lo = std::max(lo, fa[k] / (fa[k] - fb[k]));
    else if (fb[k] < 0)
      hi = std::min(hi, fa[k] / (fa[k] - fb[k]));
  }
  if (!(lo <= hi)) return false;  // also rejects NaN
  *t0 = lo, *t1 = hi;
  return true;
}

// Pixel indices i whose centre i + 0.5 lies in [lo, hi), clamped to [0, n).
void centre_range(float lo, float hi, int n, int* first, int* last) {
  *first = std::max(0, static_cast<int>(std::ceil(lo - 0.5f)));
  *last = std::min(n - 1, static_cast<int>(std::ceil(hi - 0.5f)) - 1);
}

}  // namespace

void SplatLayer::begin(int width, int height, const Mat4d& clip_from_world, int threads) {
  width_ = std::max(0, width), height_ = std::max(0, height);
  threads_ = threads;
  tiles_x_ = (width_ + kTile - 1) / kTile, tiles_y_ = (height_ + kTile - 1) / kTile;
  const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  rgba_.assign(4 * pixels, 0);
  depth_.resize(pixels);
  touched_.assign(static_cast<std::size_t>(tiles_x_ * tiles_y_), 0);
  clip_ = clip_from_world.cast<float>();
  fragments_ = 0;
}

// round(c·a / 255) for c, a in 0…255, exactly, in integers.
inline int times_alpha(int c, int a) {
  const int t = c * a + 128;
  return (t + (t >> 8)) >> 8;
}

// What one fragment adds under glBlendFunc(GL_SRC_ALPHA, GL_ONE): round(channel·alpha) for R, G,
// B and A, packed little-endian as the layer stores them.
inline std::uint32_t premultiplied(int r, int g, int b, int a) {
  return static_cast<std::uint32_t>(times_alpha(r, a)) | static_cast<std::uint32_t>(times_alpha(g, a)) << 8 |
         static_cast<std::uint32_t>(times_alpha(b, a)) << 16 | static_cast<std::uint32_t>(times_alpha(a, a)) << 24;
}

// The four bytes at p plus `add`, each saturating at 255 (RGBA8 blending).
inline void add_saturated(std::uint8_t* p, std::uint32_t add) {
  std::uint32_t dst;
  std::memcpy(&dst, p, 4);
#if defined(__SSE2__)
  dst = static_cast<std::uint32_t>(_mm_cvtsi128_si32(
      _mm_adds_epu8(_mm_cvtsi32_si128(static_cast<int>(dst)), _mm_cvtsi32_si128(static_cast<int>(add)))));
#elif defined(__wasm_simd128__)
  dst = static_cast<std::uint32_t>(wasm_i32x4_extract_lane(
      wasm_u8x16_add_sat(wasm_i32x4_splat(static_cast<int>(dst)), wasm_i32x4_splat(static_cast<int>(add))), 0));
#else
  std::uint32_t sum = 0;
  for (int k = 0; k < 32; k += 8) sum |= std::min(255u, ((dst >> k) & 255u) + ((add >> k) & 255u)) << k;
  dst = sum;
#endif
  std::memcpy(p, &dst, 4);
}

// premultiplied() from interpolated float channels, four lanes at once: round(c · a/255) with c
// and a clamped to 0…255 (the integer version's result on rounded inputs, up to a unit where the
// float product falls within rounding of a half). NaN adds nothing.
inline std::uint32_t premultiplied(SplatLayer::Color4 c) {
  using Color4 = SplatLayer::Color4;
  const Color4 zero{}, top = zero + 255.0f;
  c = vector128::max_of(c, zero);  // (c < 0) ? 0 : c, and the like: NaN stays and is caught below
  c = vector128::min_of(c, top);
  const Color4 product = c * (c[3] * (1.0f / 255.0f)) + 0.5f;
#if defined(__SSE2__)
  const __m128i lanes = _mm_cvttps_epi32(__m128(product));  // 0 … 255 (NaN → 0x80000000, saturates to 0)
  return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(lanes, lanes), lanes)));
#elif defined(__wasm_simd128__)
  const v128_t lanes = wasm_i32x4_trunc_sat_f32x4(reinterpret_cast<v128_t>(product));  // 0 … 255, NaN → 0
  return static_cast<std::uint32_t>(
      wasm_i32x4_extract_lane(wasm_i8x16_shuffle(lanes, lanes, 0, 4, 8, 12, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0), 0));
#else
  std::uint32_t packed = 0;
  for (int k = 0; k < 4; ++k)
    packed |= static_cast<std::uint32_t>(product[k] >= 0 ? static_cast<int>(product[k]) : 0) << (8 * k);
  return packed;
#endif
}

namespace {
// Window depth z ∈ [0, 1] as GL's 24-bit fixed point.
inline std::uint32_t depth24(float z) {
  return static_cast<std::uint32_t>(std::clamp(z, 0.0f, 1.0f) * 16777215.0f + 0.5f);
}
}  // namespace

inline void SplatLayer::fragment(int x, int y, std::uint32_t z24, std::uint32_t color, std::size_t& count) {
  const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  // GL_LESS against the 24-bit depth GL stored (the top 24 bits of the GL_UNSIGNED_INT readback).
  if (!(z24 < (depth_[i] >> 8))) return;
  add_saturated(&rgba_[4 * i], color);
  // Written only when it changes: bands on the two sides of a cache line of touched_ run on
  // different threads, and a store per fragment would bounce that line between their cores.
  // (x, y ≥ 0: unsigned shifts rather than signed divisions.)
  std::uint8_t& touched = touched_[(static_cast<std::size_t>(y) / kTile) * static_cast<std::size_t>(tiles_x_) +
                                   static_cast<std::size_t>(x) / kTile];
  if (!touched) touched = 1;
  ++count;
}

SplatLayer::Color4 SplatLayer::color4(const std::uint8_t* c) {
  using Bytes = std::uint8_t __attribute__((vector_size(4)));
  Bytes bytes;
  std::memcpy(&bytes, c, 4);
  return __builtin_convertvector(bytes, Color4);
}

void SplatLayer::segment(const Vec4f& a, const Vec4f& b, const std::uint8_t* ca, const std::uint8_t* cb, float half,
                         Band band, std::size_t& count) {
  float t0, t1;
  if (!clip_segment(a, b, &t0, &t1)) return;
  const Vec4f p = lerp(a, b, t0), q = lerp(a, b, t1);
  const Color4 from = color4(ca), to = color4(cb);
  window_segment(window(p), window(q), from + t0 * (to - from), from + t1 * (to - from), half, band, count);
}

Vec3f SplatLayer::window(const Vec4f& c) const {
  // glViewport(0, 0, width, height), glDepthRange(0, 1).
  const float inverse_w = 1.0f / c.w;
  return {(c.x * inverse_w + 1) * (0.5f * static_cast<float>(width_)),
          (c.y * inverse_w + 1) * (0.5f * static_cast<float>(height_)), 0.5f * (c.z * inverse_w + 1)};
}

void SplatLayer::window_segment(const Vec3f& p, const Vec3f& q, Color4 c0, Color4 c1, float half, Band band,
                                std::size_t& count) {
  const float dx = q.x - p.x, dy = q.y - p.y;
  // One fragment per pixel centre along the major axis, centres in [start, end): the end pixel is
  // excluded (a zero-length segment draws nothing) and on average as many fragments are drawn as
  // llvmpipe's diamond-exit rasteriser draws (measured over random short segments: equal to 0.1 %).
  // `half` either side along the minor axis.
  const bool x_major = std::abs(dx) >= std::abs(dy);
  const float major0 = x_major ? p.x : p.y, major1 = x_major ? q.x : q.y, minor0 = x_major ? p.y : p.x;
  const float dmajor = x_major ? dx : dy, dminor = x_major ? dy : dx;
  if (dmajor == 0) return;
  const int major_n = x_major ? width_ : height_, minor_n = x_major ? height_ : width_;
  int first, last;
  if (dmajor > 0)
    centre_range(major0, major1, major_n, &first, &last);
  else {
    // Centres in (end, start]: the mirror image of the half-open range.
    first = std::max(0, static_cast<int>(std::floor(major1 - 0.5f)) + 1);
    last = std::min(major_n - 1, static_cast<int>(std::floor(major0 - 0.5f)));
  }
  // Only the band's rows: along the major axis when it is y; when it is x, the columns where the
  // line passes within the band's rows (widened by the half width and a pixel: the exact rows are
  // still clipped per column below) — a long segment crossing many bands costs each only its part.
  if (!x_major) {
    first = std::max(first, band.y0), last = std::min(last, band.y1 - 1);
  } else if (dminor != 0) {
    const float slope_inverse = dmajor / dminor;  // columns per row
    float from = major0 + (static_cast<float>(band.y0) - half - 1 - minor0) * slope_inverse - 0.5f;
    float to = major0 + (static_cast<float>(band.y1) + half + 1 - minor0) * slope_inverse - 0.5f;
    if (from > to) std::swap(from, to);
    first = std::max(first, static_cast<int>(std::floor(std::max(from, -1.0f))));
    last = std::min(last, static_cast<int>(std::ceil(std::min(to, static_cast<float>(major_n)))));
  }
  if (first > last) return;
  // Every attribute is linear along the major axis: evaluated at the first centre, then stepped.
  // (Centres lie in [start, end), so t stays in [0, 1] up to rounding, which the clamps absorb.)
  const float inverse = 1.0f / dmajor, t = (static_cast<float>(first) + 0.5f - major0) * inverse;
  const float minor_step = dminor * inverse, depth_step = (q.z - p.z) * inverse;
  float minor = minor0 + t * dminor - half, depth = p.z + t * (q.z - p.z);  // minor: the low edge
  const Color4 color_step = (c1 - c0) * inverse;
  Color4 color = c0 + t * (c1 - c0);
  const int lo_limit = x_major ? band.y0 : 0, hi_limit = x_major ? band.y1 - 1 : minor_n - 1;
  const int span = static_cast<int>(2 * half);  // pixels across: centres in [m − half, m + half)
  for (int i = first; i <= last; ++i, minor += minor_step, depth += depth_step, color += color_step) {
    // The first centre j + 0.5 ≥ minor, i.e. j = ⌈minor − 0.5⌉; `span` centres from there.
    const int j0 = static_cast<int>(std::ceil(minor - 0.5f));
    const int lo = std::max(j0, lo_limit), hi = std::min(j0 + span - 1, hi_limit);
    if (lo > hi) continue;
    const std::uint32_t packed = premultiplied(color);
    const std::uint32_t z24 = depth24(depth);
    for (int j = lo; j <= hi; ++j) {
      if (x_major)
        fragment(i, j, z24, packed, count);
      else
        fragment(j, i, z24, packed, count);
    }
  }
}

// Records carry a conservative row range [y_lo, y_hi]. One shorter than a tile is binned by the
// tile holding its first row (row-major), so it can reach at most into the next tile row; the rest
// ("spanning": long, or cut by the near plane) go to a last bin that every band visits. Bands clip
// every record to their rows.
void SplatLayer::sort_by_tile(ThreadPool* pool) {
  const std::size_t n = records_.size(), tiles = static_cast<std::size_t>(tiles_x_ * tiles_y_), bins = tiles + 1;
  const float hw = 0.5f * static_cast<float>(width_);
  // A parallel counting sort: each chunk of records keys and counts its own, the counts are summed
  // into each chunk's start per bin (chunk order within a bin, so the order does not depend on the
  // thread count), and each chunk scatters its records.
  const std::size_t chunks = pool ? static_cast<std::size_t>(2 * pool->size()) : 1;
  const std::size_t per_chunk = (n + chunks - 1) / chunks;
  keys_.resize(n);
  chunk_bins_.assign(chunks * (bins + 1), 0);
  const auto run = [&](const auto& task) {
    if (pool)
      pool->run(chunks, task, threads_);
    else
      for (std::size_t c = 0; c < chunks; ++c) task(c);
  };
  run([&](std::size_t c) {
    std::uint32_t* count = &chunk_bins_[c * (bins + 1)];
    for (std::size_t i = c * per_chunk; i < std::min(n, (c + 1) * per_chunk); ++i) {
      const Record& r = records_[i];
      std::uint32_t key = static_cast<std::uint32_t>(tiles);
      if (r.y_lo > r.y_hi)
        key = static_cast<std::uint32_t>(bins);  // nothing to draw: dropped
      else if (r.y_hi - r.y_lo < kTile && r.a.w > 0) {
        const float x = r.window ? r.a.x : (r.a.x / r.a.w + 1) * hw;
        const int tx = std::clamp(static_cast<int>(x) / kTile, 0, tiles_x_ - 1);
        key = static_cast<std::uint32_t>((r.y_lo / kTile) * tiles_x_ + tx);
      }
      keys_[i] = key;
      ++count[key];  // the drop bin is bins: counted in the last slot, never placed
    }
  });
  bin_start_.assign(bins + 1, 0);
  std::uint32_t total = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    bin_start_[k] = total;
    for (std::size_t c = 0; c < chunks; ++c) {
      std::uint32_t& slot = chunk_bins_[c * (bins + 1) + k];
      const std::uint32_t count = slot;
      slot = total;  // now: where chunk c's records of bin k start
      total += count;
    }
  }
  bin_start_[bins] = total;
  sorted_.resize(total);
  run([&](std::size_t c) {
    std::uint32_t* next = &chunk_bins_[c * (bins + 1)];
    for (std::size_t i = c * per_chunk; i < std::min(n, (c + 1) * per_chunk); ++i)
      if (keys_[i] < bins) sorted_[next[keys_[i]]++] = records_[i];
  });
}

template <typename Draw> void SplatLayer::raster(ThreadPool* pool, const Draw& draw) {
  sort_by_tile(pool);
  constexpr int kBandTiles = 2;  // tile rows per task
  const std::size_t tasks = static_cast<std::size_t>((tiles_y_ + kBandTiles - 1) / kBandTiles);
  const std::size_t spanning_begin = bin_start_[static_cast<std::size_t>(tiles_x_ * tiles_y_)],
                    spanning_end = sorted_.size();
  std::vector<std::size_t> counts(tasks, 0);
  const auto band_task = [&](std::size_t t) {
    const int ty0 = static_cast<int>(t) * kBandTiles, ty1 = std::min(tiles_y_, ty0 + kBandTiles);
    const Band band{ty0 * kTile, std::min(height_, ty1 * kTile)};
    std::size_t count = 0;
    // Short records starting in the tile row above may reach into this band.
    const std::size_t begin = bin_start_[static_cast<std::size_t>(std::max(0, ty0 - 1) * tiles_x_)];
    const std::size_t end = bin_start_[static_cast<std::size_t>(ty1 * tiles_x_)];
    for (std::size_t k = begin; k < end; ++k) {
      const Record& r = sorted_[k];
      if (r.y_hi >= band.y0 && r.y_lo < band.y1) draw(r, band, count);
    }
    for (std::size_t k = spanning_begin; k < spanning_end; ++k) {
      const Record& r = sorted_[k];
      if (r.y_hi >= band.y0 && r.y_lo < band.y1) draw(r, band, count);
    }
    counts[t] = count;
  };
  if (pool)
    pool->run(tasks, band_task, threads_);
  else
    for (std::size_t t = 0; t < tasks; ++t) band_task(t);
  for (const std::size_t c : counts) fragments_ += c;
}

namespace {
struct AlphaPlane {
  int width = 0, height = 0;
  std::vector<std::uint8_t> alpha;
};

// Conservative pixel rows of [lo, hi] widened by `margin`, clamped to [0, n − 1].
void row_range(float lo, float hi, float margin, int n, std::int32_t* first, std::int32_t* last) {
  if (!(lo <= hi)) {  // NaN
    *first = 1, *last = 0;
    return;
  }
  *first = static_cast<std::int32_t>(std::max(0.0f, std::floor(lo - margin)));
  *last = static_cast<std::int32_t>(std::min(static_cast<float>(n - 1), std::ceil(hi + margin)));
}
bool in_depth_range(const Vec4f& c) { return c.w > 0 && -c.w <= c.z && c.z <= c.w; }
}  // namespace

template <typename Finish> void SplatLayer::project(std::size_t n, const particles::ParticleState& s,
                                                    std::span<const std::uint8_t> colors, ThreadPool* pool,
                                                    const Finish& finish) {
  records_.resize(n);
  constexpr std::size_t kChunk = 8192;  // parallel chunks: each record is its own
  const auto chunk_task = [&](std::size_t chunk) {
    for (std::size_t i = chunk * kChunk; i < std::min(n, (chunk + 1) * kChunk); ++i) {
      Record& r = records_[i];
      r.a = transform(clip_, static_cast<float>(s.px[i]), static_cast<float>(s.py[i]), static_cast<float>(s.pz[i]));
      std::copy_n(&colors[8 * i], 8, r.color);
      r.window = false;
      finish(i, r);
    }
  };
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  if (pool)
    pool->run(chunks, chunk_task, threads_);
  else
    for (std::size_t c = 0; c < chunks; ++c) chunk_task(c);
}

void SplatLayer::lines(std::span<const float> tails, const particles::ParticleState& s,
                       std::span<const std::uint8_t> colors, float width, ThreadPool* pool) {
  const std::size_t n = std::min({s.size(), tails.size() / 3, colors.size() / 8});
  // Non-antialiased wide lines: the width rounds to an integer ≥ 1 (as llvmpipe draws them).
  const float half = 0.5f * std::max(1.0f, std::round(width)), margin = 1 + std::round(width);
  // Most segments lie between the near and far planes and are kept in window coordinates, so the
  // rasteriser neither clips nor divides.
  project(n, s, colors, pool, [&](std::size_t i, Record& r) {
    r.b = transform(clip_, tails[3 * i], tails[3 * i + 1], tails[3 * i + 2]);
    r.window = in_depth_range(r.a) && in_depth_range(r.b);
    if (r.window) {
      const Vec3f a = window(r.a), b = window(r.b);
      r.a = {a.x, a.y, a.z, 1}, r.b = {b.x, b.y, b.z, 1};
      row_range(std::min(a.y, b.y), std::max(a.y, b.y), margin, height_, &r.y_lo, &r.y_hi);
    } else {
      r.y_lo = 0, r.y_hi = height_ - 1;  // clipped by the near or far plane: spanning
    }
  });
  raster(pool, [&](const Record& r, Band band, std::size_t& count) {
    if (r.window)
      window_segment({r.b.x, r.b.y, r.b.z}, {r.a.x, r.a.y, r.a.z}, color4(r.color), color4(r.color + 4), half, band,
                     count);
    else
      segment(r.b, r.a, r.color, r.color + 4, half, band, count);
  });
}

void SplatLayer::points(const particles::ParticleState& s, std::span<const std::uint8_t> colors, float size,
                        ThreadPool* pool) {
  const std::size_t n = std::min(s.size(), colors.size() / 8);
  const float hw = 0.5f * static_cast<float>(width_), hh = 0.5f * static_cast<float>(height_),
              half = 0.5f * std::max(1.0f, size);
  project(n, s, colors, pool, [&](std::size_t, Record& r) {
    // A point is clipped by its vertex against the near and far planes; its square may overlap
    // the viewport's edges.
    if (in_depth_range(r.a)) {
      const float y = (r.a.y / r.a.w + 1) * hh;
      row_range(y, y, half + 1, height_, &r.y_lo, &r.y_hi);
    } else {
      r.y_lo = 1, r.y_hi = 0;
    }
  });
  raster(pool, [&](const Record& r, Band band, std::size_t& count) {
    const Vec4f& c = r.a;
    const float x = (c.x / c.w + 1) * hw, y = (c.y / c.w + 1) * hh;
    int x_lo, x_hi, y_lo, y_hi;
    centre_range(x - half, x + half, width_, &x_lo, &x_hi);
    centre_range(y - half, y + half, height_, &y_lo, &y_hi);
    y_lo = std::max(y_lo, band.y0), y_hi = std::min(y_hi, band.y1 - 1);
    const std::uint8_t* col = r.color + 4;
    const std::uint32_t z24 = depth24(0.5f * (c.z / c.w + 1));
    const std::uint32_t packed = premultiplied(col[0], col[1], col[2], col[3]);
    for (int py = y_lo; py <= y_hi; ++py)
      for (int px = x_lo; px <= x_hi; ++px) fragment(px, py, z24, packed, count);
  });
}

void SplatLayer::sprites(const particles::ParticleState& s, std::span<const std::uint8_t> colors, const Vec3d& right,
                         const Vec3d& up, double side, const std::vector<Image>& mips, ThreadPool* pool) {
  if (mips.empty()) return;
  const std::size_t n = std::min(s.size(), colors.size() / 8);
  const float hw = 0.5f * static_cast<float>(width_), hh = 0.5f * static_cast<float>(height_);
  // The corners are p ± r ± u: in clip space c ± R ± U, with R and U the images of the offsets.
  // The quad faces the camera, so its corners share c.w (R.w = U.w = 0): it projects to a screen
  // rectangle. Quads whose centre is outside the near or far plane are skipped.
  const Vec3f r(right * (side / 2)), u(up * (side / 2));
  const float* m = clip_.c.data();
  const float Rx = m[0] * r.x + m[4] * r.y + m[8] * r.z, Uy = m[1] * u.x + m[5] * u.y + m[9] * u.z;
  const int base = mips.front().width;
  // Each level's alpha, rows bottom-up as GL's texture rows (gl::upload_texture flips the image).
  std::vector<AlphaPlane> planes;
  for (const Image& mip : mips) {
    AlphaPlane& plane = planes.emplace_back();
    plane.width = mip.width, plane.height = mip.height;
    plane.alpha.resize(static_cast<std::size_t>(mip.width) * static_cast<std::size_t>(mip.height));
    for (int tv = 0; tv < mip.height; ++tv)
      for (int tu = 0; tu < mip.width; ++tu)
        plane.alpha[static_cast<std::size_t>(tv * mip.width + tu)] = mip.at(tu, mip.height - 1 - tv)[mip.channels - 1];
  }
  project(n, s, colors, pool, [&](std::size_t, Record& rec) {
    if (in_depth_range(rec.a)) {
      const float y = (rec.a.y / rec.a.w + 1) * hh, ey = std::abs(Uy) / rec.a.w * hh;
      row_range(y - ey, y + ey, 1, height_, &rec.y_lo, &rec.y_hi);
    } else {
      rec.y_lo = 1, rec.y_hi = 0;
    }
  });
  raster(pool, [&](const Record& rec, Band band, std::size_t& count) {
    const Vec4f& c = rec.a;
    const float w = c.w;
    const float x = (c.x / w + 1) * hw, y = (c.y / w + 1) * hh, z = 0.5f * (c.z / w + 1);
    const float ex = std::abs(Rx) / w * hw, ey = std::abs(Uy) / w * hh;  // half sides in pixels
    if (!(ex > 0 && ey > 0)) return;
    int x_lo, x_hi, y_lo, y_hi;
    centre_range(x - ex, x + ex, width_, &x_lo, &x_hi);
    centre_range(y - ey, y + ey, height_, &y_lo, &y_hi);
    y_lo = std::max(y_lo, band.y0), y_hi = std::min(y_hi, band.y1 - 1);
    if (x_lo > x_hi || y_lo > y_hi) return;
    // GL_LINEAR_MIPMAP_NEAREST: level ≈ round(log2(texels per pixel)), bilinear within it.
    const float rho = static_cast<float>(base) / (2 * std::min(ex, ey));
    const int level =
        rho <= 1 ? 0
                 : std::min(static_cast<int>(mips.size()) - 1, static_cast<int>(std::ceil(std::log2(rho) + 0.5f)) - 1);
    const AlphaPlane& tex = planes[static_cast<std::size_t>(level)];
    const int tw = tex.width, th = tex.height;
    const std::uint32_t z24 = depth24(z);
    const Color4 head = color4(rec.color + 4);
    // Texel coordinates stepped per pixel: u = (px + ½ − left)·tw/(2·ex) − ½, likewise v. Within
    // the sprite u, v ≥ −1, so ⌊u⌋ = int(u + 1) − 1; GL_REPEAT wraps them (a mask for the
    // power-of-two sprites mip_chain makes, a modulo otherwise).
    const float u_step = static_cast<float>(tw) / (2 * ex), v_step = static_cast<float>(th) / (2 * ey);
    const float u_first = (static_cast<float>(x_lo) + 0.5f - (x - ex)) * u_step - 0.5f;
    const auto wrap = [](int i, int n) { return (n & (n - 1)) == 0 ? i & (n - 1) : ((i % n) + n) % n; };
    float v = (static_cast<float>(y_lo) + 0.5f - (y - ey)) * v_step - 0.5f;
    for (int py = y_lo; py <= y_hi; ++py, v += v_step) {
      const int v0 = static_cast<int>(v + 1.0f) - 1;
      const float fv = v - static_cast<float>(v0);
      const std::uint8_t* row0 = &tex.alpha[static_cast<std::size_t>(wrap(v0, th)) * static_cast<std::size_t>(tw)];
      const std::uint8_t* row1 = &tex.alpha[static_cast<std::size_t>(wrap(v0 + 1, th)) * static_cast<std::size_t>(tw)];
      float u = u_first;
      for (int px = x_lo; px <= x_hi; ++px, u += u_step) {
        const int u0 = static_cast<int>(u + 1.0f) - 1;
        const float fu = u - static_cast<float>(u0);
        const int a = wrap(u0, tw), b = wrap(u0 + 1, tw);
        const float t = (1 - fv) * ((1 - fu) * row0[a] + fu * row0[b]) + fv * ((1 - fu) * row1[a] + fu * row1[b]);
        // GL_MODULATE with a white sprite: colour unchanged, alpha · texel alpha.
        Color4 c = head;
        c[3] *= t * (1.0f / 255.0f);
        fragment(px, py, z24, premultiplied(c), count);
      }
    }
  });
}

}  // namespace cglab
