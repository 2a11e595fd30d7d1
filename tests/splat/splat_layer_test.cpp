// The CPU splat layer (src/splat/splat_layer.h) on its own, without GL: GL's rasterisation rules
// for one segment and one point worked out by hand, the depth test, clipping at the far plane,
// and bands rasterised on several threads. (Against the GL path: tests/particles/particles_lab_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/math/mat.h"
#include "core/thread_pool.h"
#include "particles/particle_state.h"
#include "splat/splat_layer.h"

namespace cglab {
namespace {

// Starts a frame whose clip space is the world (x, y ∈ [−1, 1] span the layer) over a cleared
// depth buffer (1.0 everywhere).
void begin_cleared(SplatLayer& layer, int w, int h) {
  layer.begin(w, h, Mat4d::identity());
  std::fill(layer.depth(), layer.depth() + w * h, 0xFFFFFFFFu);
}

// Clip coordinate of a window coordinate (pixels) along a side of n pixels.
double to_clip(double pixel, int n) { return pixel / n * 2 - 1; }

// One particle at clip position p.
particles::ParticleState particle_at(const Vec3d& p) {
  particles::ParticleState s;
  s.resize(1);
  s.set_position(0, p);
  return s;
}

// The layer on its own: GL's rules for one segment and one point, and the depth test.
TEST(SplatLayer, OneFragmentPerColumnHalfOpenAndDepthTested) {
  SplatLayer layer;
  const int w = 64, h = 16;
  begin_cleared(layer, w, h);
  // From pixel x = 8.5 to x = 40.5 on row 4 (y = 4.5): columns 8 … 39, the end pixel excluded.
  const auto to_clip_x = [&](double px) { return to_clip(px, w); };
  const auto to_clip_y = [&](double py) { return to_clip(py, h); };
  particles::ParticleState s = particle_at({to_clip_x(40.5), to_clip_y(4.5), 0});
  const std::vector<float> tail{static_cast<float>(to_clip_x(8.5)), static_cast<float>(to_clip_y(4.5)), 0.f};
  const std::vector<std::uint8_t> colors{255, 0, 0, 255, 255, 0, 0, 255};
  layer.lines(tail, s, colors, 1.0f);
  EXPECT_EQ(layer.fragments(), 32u);
  const auto red = [&](int x, int y) { return layer.pixels()[4 * (y * w + x)]; };
  EXPECT_EQ(red(8, 4), 255);
  EXPECT_EQ(red(39, 4), 255);
  EXPECT_EQ(red(40, 4), 0);
  EXPECT_EQ(red(20, 3) + red(20, 5), 0);
  // Depth in front of the segment (z = 0 is window depth 0.5) on the left half hides it there.
  layer.begin(w, h, Mat4d::identity());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) layer.depth()[y * w + x] = x < 24 ? 0x40000000u : 0xFFFFFFFFu;
  layer.lines(tail, s, colors, 1.0f);
  EXPECT_EQ(layer.fragments(), 16u);  // columns 24 … 39
  EXPECT_EQ(red(20, 4), 0);
  // A 2-pixel point covers the 2 × 2 pixels whose centres are within ±1 of it; additive, saturating.
  begin_cleared(layer, w, h);
  s.set_position(0, {to_clip_x(10.0), to_clip_y(6.0), 0});
  const std::vector<std::uint8_t> half_red{0, 0, 0, 0, 200, 0, 0, 128};
  layer.points(s, half_red, 2.0f);
  EXPECT_EQ(layer.fragments(), 4u);
  EXPECT_EQ(red(9, 5), 100);  // round(200 · 128 / 255)
  EXPECT_EQ(red(10, 6), 100);
  EXPECT_EQ(red(11, 6), 0);
  layer.points(s, half_red, 2.0f);
  layer.points(s, half_red, 2.0f);
  EXPECT_EQ(red(9, 5), 255);
}

// A segment leaving the view volume takes the clipping path: here its head lies beyond the far
// plane (clip z = 3 > w = 1), so only the part up to z = w is drawn — a third of the way from the
// tail, x = 8.5 + 32/3 = 19.17: the columns whose centres lie in [8.5, 19.17), 8 … 18.
TEST(SplatLayer, SegmentThroughTheFarPlaneIsClippedWhereItLeaves) {
  SplatLayer layer;
  const int w = 64, h = 16;
  begin_cleared(layer, w, h);
  const double y = to_clip(4.5, h);
  const particles::ParticleState s = particle_at({to_clip(40.5, w), y, 3.0});
  const std::vector<float> tail{static_cast<float>(to_clip(8.5, w)), static_cast<float>(y), 0.f};
  const std::vector<std::uint8_t> colors{255, 0, 0, 255, 255, 0, 0, 255};
  layer.lines(tail, s, colors, 1.0f);
  EXPECT_EQ(layer.fragments(), 11u);
  const auto red = [&](int x) { return layer.pixels()[4 * (4 * w + x)]; };
  EXPECT_EQ(red(8), 255);
  EXPECT_EQ(red(18), 255);
  EXPECT_EQ(red(19), 0);
}

// A long x-major segment crosses several bands of rows (each band is rasterised on its own, on the
// pool's threads, and clips the segment to its columns): every column still gets exactly its one
// fragment. From (10.3, 5.6) to (210.3, 205.6): y = x − 4.7, so column i (centre i + 0.5) lights
// the row whose centre is within ½ of i − 4.2, row i − 5, for i = 10 … 209.
TEST(SplatLayer, LongSegmentAcrossBandsLightsOnePixelPerColumn) {
  SplatLayer layer;
  const int w = 256, h = 256;
  begin_cleared(layer, w, h);
  const particles::ParticleState s = particle_at({to_clip(210.3, w), to_clip(205.6, h), 0});
  const std::vector<float> tail{static_cast<float>(to_clip(10.3, w)), static_cast<float>(to_clip(5.6, h)), 0.f};
  const std::vector<std::uint8_t> colors{0, 255, 0, 255, 0, 255, 0, 255};
  ThreadPool pool(2);
  layer.lines(tail, s, colors, 1.0f, &pool);
  EXPECT_EQ(layer.fragments(), 200u);
  for (int x = 0; x < w; ++x) {
    int lit = 0, row = -1;
    for (int yy = 0; yy < h; ++yy)
      if (layer.pixels()[4 * (yy * w + x) + 1] != 0) ++lit, row = yy;
    if (x >= 10 && x <= 209) {
      EXPECT_EQ(lit, 1) << "column " << x;
      EXPECT_EQ(row, x - 5) << "column " << x;
    } else {
      EXPECT_EQ(lit, 0) << "column " << x;
    }
  }
}

}  // namespace
}  // namespace cglab
