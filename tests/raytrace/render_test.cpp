// The camera's pixel mapping and the illumination equation term by term on tiny scenes, each
// expected value worked out by hand from docs/reference.md's formulas (not from the renderer).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "raytrace/accelerator.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_helpers.h"
#include "raytrace/scene_parser.h"

using namespace cglab;
using namespace cglab::raytrace;

namespace {

using cglab::raytrace::testing::parse;
using cglab::raytrace::testing::render_scene;

int byte(double c) { return static_cast<int>(std::lround(255 * std::clamp(c, 0.0, 1.0))); }

// The color of pixel (i, j) as the renderer stores it (round(255·clamp(c))).
std::array<int, 3> pixel(const RenderResult& r, int i, int j) {
  const Vec3d c = r.frame.color(i, j);
  return {to_byte(c.x), to_byte(c.y), to_byte(c.z)};
}

// A 3×3 image whose center pixel (1, 1) looks straight down −z from the origin.
const std::string kCamera = "image 3 3\nfrustum -1 1 -1 1 1\n";

}  // namespace

TEST(RaytraceCamera, PixelMappingAxisAligned) {
  Camera c;
  c.width = 5, c.height = 3;
  c.left = -2, c.right = 2, c.bottom = -1, c.top = 0.5, c.near = 1.5;
  const RayCamera camera(c);
  // (L + i(R−L)/(W−1), B + j(T−B)/(H−1), −N) with the default lookat (identity frame).
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 5; ++i) {
      const Ray r = camera.ray(i, j);
      EXPECT_DOUBLE_EQ(r.direction.x, -2 + i * 1.0);
      EXPECT_DOUBLE_EQ(r.direction.y, -1 + j * 0.75);
      EXPECT_DOUBLE_EQ(r.direction.z, -1.5);
      EXPECT_EQ(r.origin, Vec3d(0, 0, 0));
    }
}

TEST(RaytraceCamera, PixelMappingInLookatFrame) {
  // Looking along +x with z up: f = x, s = f × U = −y, u = s × f = z, so a camera-space point
  // (x, y, −N) is the world direction (N, −x, y).
  Camera c;
  c.width = 2, c.height = 2;
  c.left = -1, c.right = 3, c.bottom = -2, c.top = 2, c.near = 2;
  c.eye = {1, 2, 3};
  c.center = {11, 2, 3};
  c.up = {0, 0, 7};  // any length
  const RayCamera camera(c);
  const Ray r = camera.ray(1, 0);  // camera-space (3, −2, −2)
  EXPECT_EQ(r.origin, Vec3d(1, 2, 3));
  EXPECT_NEAR(r.direction.x, 2, 1e-15);
  EXPECT_NEAR(r.direction.y, -3, 1e-15);
  EXPECT_NEAR(r.direction.z, -2, 1e-15);
}

TEST(RaytraceShading, AmbientDiffuseSpecularByHand) {
  // Center ray (0,0,−1) hits the unit sphere at (0,0,−2): N = V = (0,0,1). The light at (2,3,4)
  // gives L = (2,3,6)/7, N·L = 6/7, R = 2(N·L)N − L = (−2,−3,6)/7, R·V = 6/7.
  const Scene s = parse(kCamera +
                        "ambient 0.5 0.4 0.3\nlight 2 3 4 1 0.8 0.6\n"
                        "material m ka 0.2 0.2 0.2 kd 0.5 0.25 0.1 ks 0.3 0.3 0.3 shininess 10\n"
                        "sphere 0 0 -3 1 m\n");
  const RenderResult r = render_scene(s);
  const double nl = 6.0 / 7.0, rv_s = std::pow(6.0 / 7.0, 10);
  const double expected[3] = {0.2 * 0.5 + 1.0 * (0.5 * nl + 0.3 * rv_s), 0.2 * 0.4 + 0.8 * (0.25 * nl + 0.3 * rv_s),
                              0.2 * 0.3 + 0.6 * (0.1 * nl + 0.3 * rv_s)};
  const Vec3d c = r.frame.color(1, 1);
  EXPECT_NEAR(c.x, expected[0], 1e-12);
  EXPECT_NEAR(c.y, expected[1], 1e-12);
  EXPECT_NEAR(c.z, expected[2], 1e-12);
  EXPECT_EQ(pixel(r, 1, 1), (std::array<int, 3>{byte(expected[0]), byte(expected[1]), byte(expected[2])}));
  EXPECT_EQ(r.stats.eye_rays, 9u);
  EXPECT_EQ(r.frame.ids[r.frame.index(1, 1)], 1u);
}

TEST(RaytraceShading, LightBehindSurfaceAddsNothingAndCastsNoShadowRay) {
  const Scene s = parse(kCamera +
                        "ambient 1 1 1\nlight 0 0 -10 1 1 1\nmaterial m ka 0.25 0.25 0.25 kd 1 1 1 ks 1 1 1\n"
                        "sphere 0 0 -3 1 m\n");
  const RenderResult r = render_scene(s);
  EXPECT_NEAR(r.frame.color(1, 1).x, 0.25, 1e-15);
  EXPECT_EQ(r.stats.shadow_rays, 0u);
}

TEST(RaytraceShading, ShadowRayBlockedByAnyObjectEvenTransmitting) {
  // The light straight above the hit point along N; a small glass sphere between them.
  const Scene s = parse(kCamera +
                        "ambient 1 1 1\nlight 0 0 10 1 1 1\n"
                        "material m ka 0.1 0.1 0.1 kd 0.5 0.5 0.5\nmaterial glass transmit 1 1\n"
                        "sphere 0 0 -3 1 m\nsphere 0 0 5 0.1 glass\n");
  const RenderResult r = render_scene(s);
  EXPECT_NEAR(r.frame.color(1, 1).x, 0.1, 1e-12);
  const Scene lit = parse(
      kCamera + "ambient 1 1 1\nlight 0 0 10 1 1 1\nmaterial m ka 0.1 0.1 0.1 kd 0.5 0.5 0.5\nsphere 0 0 -3 1 m\n");
  EXPECT_NEAR(render_scene(lit).frame.color(1, 1).x, 0.1 + 0.5, 1e-12);  // N·L = 1
}

TEST(RaytraceShading, MirrorRayMissingReturnsBackground) {
  // The mirror ray of the center pixel goes back along +z and misses: reflect · background.
  const Scene s = parse(kCamera + "background 0.2 0.4 0.6\nmaterial mirror reflect 0.5\nsphere 0 0 -3 1 mirror\n");
  const RenderResult r = render_scene(s);
  const Vec3d c = r.frame.color(1, 1);
  EXPECT_NEAR(c.x, 0.1, 1e-15);
  EXPECT_NEAR(c.z, 0.3, 1e-15);
}

TEST(RaytraceShading, RefractionThroughSphereWithUnitIor) {
  // IOR 1: straight through. c = ka·Ia + t·(inner hit: ka·Ia + t·background).
  const Scene s =
      parse(kCamera + "background 1 1 1\nambient 1 1 1\nmaterial g ka 0.1 0.1 0.1 transmit 0.5 1\nsphere 0 0 -3 1 g\n");
  const RenderResult r = render_scene(s);
  EXPECT_NEAR(r.frame.color(1, 1).x, 0.1 + 0.5 * (0.1 + 0.5 * 1.0), 1e-12);
}

TEST(RaytraceShading, TotalInternalReflectionGoesToMirrorUntilDepthFive) {
  // Eye inside a unit sphere of IOR 2 at (0.9,0,0), looking along +y: sin θi = 0.9, sin θt = 1.8,
  // so total internal reflection; in a sphere every chord repeats the angle, so each of the
  // depths 1…5 adds only ka·Ia and the depth-5 ray spawns nothing: 5 × 0.1 and 4 mirror rays.
  const Scene s = parse(
      "image 3 3\nfrustum -0.001 0.001 -0.001 0.001 1\nlookat 0.9 0 0 0.9 1 0 0 0 1\n"
      "ambient 1 1 1\nmaterial g ka 0.1 0.1 0.1 transmit 1 2\nsphere 0 0 0 1 g\n");
  const Accelerator accel(s);
  const Tracer tracer(s, accel);
  RayStats stats;
  const Vec3d c = tracer.trace_eye({{0.9, 0, 0}, {0, 1, 0}}, stats);
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_EQ(stats.reflect_rays, 4u);
  EXPECT_EQ(stats.refract_rays, 0u);
}

TEST(RaytraceShading, ClampOnceAtTheEnd) {
  // ka·Ia = 3 on red clamps to 255; 0.5 on green stores round(127.5) = 128.
  const Scene s = parse(kCamera + "ambient 1 1 1\nmaterial m ka 3 0.5 0\nsphere 0 0 -3 1 m\n");
  const RenderResult r = render_scene(s);
  EXPECT_EQ(pixel(r, 1, 1), (std::array<int, 3>{255, 128, 0}));
}

TEST(RaytraceRender, StratifiedSamplesStayInsideThePixel) {
  for (int n : {2, 3, 4, 5, 9, 16}) {
    std::vector<int> column(static_cast<std::size_t>(n), 0), row(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < n; ++k) {
      const Vec2d o = sample_offset(12345, k, n);
      ASSERT_GE(o.x, -0.5);
      ASSERT_LT(o.x, 0.5);
      ASSERT_GE(o.y, -0.5);
      ASSERT_LT(o.y, 0.5);
      ++column[static_cast<std::size_t>(std::floor((o.x + 0.5) * n))];
      ++row[static_cast<std::size_t>(std::floor((o.y + 0.5) * n))];
    }
    const int g = static_cast<int>(std::lround(std::sqrt(n)));
    if (g * g != n) {  // Latin hypercube: one sample in each column and each row stratum
      for (int k = 0; k < n; ++k) EXPECT_EQ(column[static_cast<std::size_t>(k)], 1) << n;
      for (int k = 0; k < n; ++k) EXPECT_EQ(row[static_cast<std::size_t>(k)], 1) << n;
    }
  }
  EXPECT_EQ(sample_offset(1, 0, 1), Vec2d(0, 0));
}

TEST(RaytraceRender, ThreadsGiveTheSameImage) {
  const Scene s = parse(
      "image 40 30\nfrustum -1 1 -0.75 0.75 1\nambient 0.2 0.2 0.2\nlight 3 3 3 1 1 1\n"
      "material m ka 1 0 0 kd 0.5 0.5 0.5 reflect 0.3\nsphere 0 0 -3 1 m\nsphere 1 0.5 -4 1 m\nplane 0 1 0 -1 m\n");
  const Accelerator accel(s);
  RenderOptions one, four;
  one.threads = 1;
  four.threads = 4;
  const RenderResult a = render(s, accel, one), b = render(s, accel, four);
  EXPECT_EQ(a.frame.color_sum, b.frame.color_sum);
  EXPECT_EQ(a.stats.total(), b.stats.total());
}

// The tile pool: every tile exactly once, worker ids in range, whatever the thread count from one
// call to the next (the pool grows and shrinks its share), with and without progress reports, and
// a call made from inside a tile (runs on that thread alone).
TEST(RaytraceRender, ForEachTileRunsEveryTileOnceAcrossCalls) {
  ThreadPool pool;  // the calling thread; for_each_tile grows it
  for (const int threads : {1, 3, 2, 8, 1, 4}) {
    for (const bool with_progress : {false, true}) {
      const int tiles = 97;
      std::vector<std::atomic<int>> seen(tiles);
      std::atomic<int> bad_worker{0};
      int last_done = 0, reports = 0;
      auto progress = [&](int done, int total) {
        EXPECT_EQ(total, tiles);
        EXPECT_GE(done, last_done);
        last_done = done;
        ++reports;
      };
      for_each_tile(
          pool, tiles, threads,
          [&](int t, int worker) {
            if (worker < 0 || worker >= threads) ++bad_worker;
            ++seen[static_cast<std::size_t>(t)];
            if (t == 5) {
              std::atomic<int> inner{0};
              for_each_tile(pool, 4, threads, [&](int, int w) { inner += w == 0 ? 1 : 100; });  // its own worker 0
              EXPECT_EQ(inner.load(), 4);
            }
          },
          with_progress ? std::function<void(int, int)>(progress) : std::function<void(int, int)>());
      for (const auto& s : seen) ASSERT_EQ(s.load(), 1) << threads << " threads";
      EXPECT_EQ(bad_worker.load(), 0);
      if (with_progress) {
        EXPECT_GT(reports, 0);
        EXPECT_EQ(last_done, tiles);
      }
    }
  }
  for_each_tile(pool, 0, 2, [](int, int) { FAIL(); });
}

TEST(RaytraceRender, ForEachTilePassesOnAnExceptionAndKeepsWorking) {
  ThreadPool pool;  // the calling thread; for_each_tile grows it
  for (const int threads : {1, 2, 4}) {
    EXPECT_THROW(for_each_tile(pool, 50, threads,
                               [](int t, int) {
                                 if (t == 17) throw std::runtime_error("tile 17");
                               }),
                 std::runtime_error);
    std::atomic<int> count{0};
    for_each_tile(pool, 50, threads, [&](int, int) { ++count; });
    EXPECT_EQ(count.load(), 50);
  }
}
