// The particles lab's CPU "splat" renderer ("≥ 60 fps with 100,000 particles on Mesa
// llvmpipe"; a GL-free library of its own): on a software GL, every GL_LINES / GL_POINTS /
// GL_QUADS primitive pays a fixed setup and binning cost (≈0.2–0.4 µs on llvmpipe) that no vertex format or state
// change removes, and at 100,000 particles that alone is 20–70 ms a frame. The particles are tiny (a segment of a few
// pixels, a 2×2 point, a 3-pixel sprite), so the lab draws them itself instead:
//   1. GL draws the scene (obstacles, markers, grid) as before;
//   2. the lab reads GL's depth buffer back (depth() — one glReadPixels, GL_UNSIGNED_INT);
//   3. this class projects every particle with the same modelview·projection GL uses, clips it,
//      and rasterises it into an RGBA8 layer with GL's rules for that primitive (a line's one
//      fragment per major-axis pixel centre, a point's square, a billboard's screen rectangle with
//      the sprite's mip level sampled bilinearly), a depth test against GL's depth (GL_LESS, no
//      depth writes — as the GL path draws with glDepthMask(GL_FALSE)) and the GL path's additive
//      blend: each fragment adds round(colour·alpha) to the layer, saturating at 255;
//   4. the lab adds the layer onto the frame with textured quads over the touched tiles only and
//      glBlendFunc(GL_ONE, GL_ONE). Saturating additions of non-negative terms commute, so the
//      sum equals GL's sequential blend of the same fragments exactly; the pictures differ only
//      where the rasterisation rules or the interpolation (screen-linear here, perspective-correct
//      in GL; float rounding) put a fragment in a neighbouring pixel or change a colour by ±1.
// No GL here: the class is plain CPU code, tested on its own and against the GL path.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "core/image.h"
#include "core/math/mat.h"
#include "core/thread_pool.h"
#include "particles/particle_state.h"

namespace cglab {

class SplatLayer {
 public:
  static constexpr int kTile = 32;  // composite granularity: only tiles holding a fragment are drawn
  // R, G, B, A as floats 0…255 in one vector (GCC/clang vector extension).
  using Color4 = float __attribute__((vector_size(16)));

  // Starts a frame: width × height pixels (row 0 at the bottom, as GL's), the world-to-clip matrix
  // (projection · modelview), and at most how many of a pool's threads the drawing calls use (0:
  // all). Clears the layer; depth() must then be filled before drawing.
  void begin(int width, int height, const Mat4d& clip_from_world, int threads = 0);
  // glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) values (24-bit depth in the top bits).
  std::uint32_t* depth() { return depth_.data(); }

  // Motion-blurred segments from tails[3i..3i+2] to the particle's position, colours[8i..8i+3] at
  // the tail and [8i+4..8i+7] at the head, `width` pixels wide (as glLineWidth, not smoothed).
  // With a pool, horizontal bands of the layer are rasterised in parallel (each pixel belongs to
  // one band, and saturating additions commute, so the layer does not depend on the split).
  void lines(std::span<const float> tails, const particles::ParticleState& state, std::span<const std::uint8_t> colors,
             float width, ThreadPool* pool = nullptr);
  // Square points of side `size` pixels (as glPointSize) at the particles, the head colours.
  void points(const particles::ParticleState& state, std::span<const std::uint8_t> colors, float size,
              ThreadPool* pool = nullptr);
  // View-aligned square billboards of side `side` world units textured with `sprite` (RGBA, its
  // mip chain as glGenerateMipmap makes it, sampled as GL_LINEAR_MIPMAP_NEAREST with GL_REPEAT,
  // modulating the head colour); right and up are the camera's axes in the world.
  void sprites(const particles::ParticleState& state, std::span<const std::uint8_t> colors, const Vec3d& right,
               const Vec3d& up, double side, const std::vector<Image>& sprite_mips, ThreadPool* pool = nullptr);

  int width() const { return width_; }
  int height() const { return height_; }
  // The layer, RGBA8, rows bottom-up: what the composite adds onto the frame.
  const std::uint8_t* pixels() const { return rgba_.data(); }
  // Tiles (kTile × kTile, row-major from the bottom left) that hold at least one fragment.
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  bool tile_touched(int tx, int ty) const { return touched_[static_cast<std::size_t>(ty * tiles_x_ + tx)] != 0; }
  std::size_t fragments() const { return fragments_; }

 private:
  // A band of rows [y0, y1) that one task owns.
  struct Band {
    int y0, y1;
  };
  // `color` is what the fragment adds: round(channel·alpha) for R, G, B, A, packed little-endian.
  void fragment(int x, int y, std::uint32_t z24, std::uint32_t color, std::size_t& count);
  // A segment in clip space: clipped to the view volume, then window_segment.
  // `half`: half the line's width in pixels.
  void segment(const Vec4f& a, const Vec4f& b, const std::uint8_t* ca, const std::uint8_t* cb, float half, Band band,
               std::size_t& count);
  // A segment in window coordinates (x, y in pixels, z in [0, 1]) with colours at its two ends.
  void window_segment(const Vec3f& p, const Vec3f& q, Color4 c0, Color4 c1, float half, Band band, std::size_t& count);
  Vec3f window(const Vec4f& clip) const;
  static Color4 color4(const std::uint8_t* rgba);
  // A particle projected to clip space (b: the tail of a segment), with its colours and the rows
  // it may touch (y_lo > y_hi: none).
  struct Record {
    Vec4f a, b;  // clip coordinates; with `window`, window coordinates (x, y, z, 1)
    std::int32_t y_lo, y_hi;
    std::uint8_t color[8];
    bool window = false;  // projected already: within the near and far planes, nothing to clip
  };
  // Fills records_ with n records in parallel chunks: each particle's clip-space position and
  // colours, then finish(index, record) for the rest.
  template <typename Finish> void project(std::size_t n, const particles::ParticleState& s,
                                          std::span<const std::uint8_t> colors, ThreadPool* pool, const Finish& finish);
  // Sorts the records and calls draw(record, band, fragment count) for each band's records.
  // (A template, defined and instantiated in the .cpp: the draw call per record is inlined.)
  template <typename Draw> void raster(ThreadPool* pool, const Draw& draw);
  // Orders records_ by screen tile (a counting sort into sorted_), so that rasterising them in that
  // order touches the layer and the depth tile by tile instead of at random — on a 100,000-particle
  // frame the difference between cache hits and misses — and so that each band's records are one
  // contiguous run.
  void sort_by_tile(ThreadPool* pool);

  int width_ = 0, height_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  int threads_ = 0;  // of the pool's threads, at most (0: all)
  Mat4f clip_;
  std::vector<std::uint8_t> rgba_;
  std::vector<std::uint32_t> depth_;
  std::vector<std::uint8_t> touched_;
  std::vector<Record> records_, sorted_;
  std::vector<std::uint32_t> keys_, chunk_bins_, bin_start_;
  std::size_t fragments_ = 0;
};

}  // namespace cglab
