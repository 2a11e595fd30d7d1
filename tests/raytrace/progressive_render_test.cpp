// raytrace/progressive_render (the window's pass/tile/budget scheduler): its first pass is the
// picture `render` makes at --spp 1 (a second code path), every later pass adds exactly 4 samples
// per pixel, the image does not depend on the thread count, a time budget stops it after the
// batch that used it up, and tiles come center first.
#include <gtest/gtest.h>

#include <cmath>

#include "raytrace/progressive_render.h"
#include "scene_helpers.h"

namespace cglab::raytrace {
namespace {

const char* kScene =
    "image 70 50\nfrustum -0.4 0.4 -0.3 0.3 1\nlookat 0 0 5  0 0 0  0 1 0\nbackground 0.1 0.2 0.3\nambient 0.2 0.2 "
    "0.2\n"
    "light 3 4 5  0.9 0.9 0.9\nmaterial shiny ka 0.2 0.1 0.1 kd 0.6 0.2 0.2 ks 0.5 0.5 0.5 shininess 40 reflect 0.3\n"
    "material glass ka 0 0 0 ks 0.5 0.5 0.5 shininess 100 transmit 0.8 1.5\n"
    "sphere -0.6 0 0  0.7 shiny\nsphere 0.7 0.1 1  0.5 glass\nplane 0 1 0  -0.7 shiny\n";

ProgressiveRender::Budget passes_budget(int passes, int threads) {
  ProgressiveRender::Budget budget;
  budget.passes = passes;
  budget.threads = threads;
  budget.pool = &shared_thread_pool();
  return budget;
}

TEST(ProgressiveRender, FirstPassIsTheOneSampleRender) {
  const Scene scene = testing::parse(kScene);
  const Accelerator accel(scene);
  ProgressiveRender progressive;
  progressive.restart(scene.camera.width, scene.camera.height);
  const RayStats stats = progressive.advance(Tracer(scene, accel), RayCamera(scene.camera), passes_budget(4, 3));
  EXPECT_EQ(progressive.pass(), 1);  // budget 0: exactly the pass that was current
  EXPECT_FALSE(progressive.done());
  EXPECT_EQ(stats.eye_rays, 70u * 50u);
  const RenderResult reference = testing::render_scene(scene);
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 70; ++i) {
      ASSERT_EQ(progressive.frame().samples[progressive.frame().index(i, j)], 1u);
      const Vec3d a = progressive.frame().color(i, j), b = reference.frame.color(i, j);
      ASSERT_EQ(a.x, b.x) << i << "," << j;
      ASSERT_EQ(a.y, b.y);
      ASSERT_EQ(a.z, b.z);
      ASSERT_EQ(progressive.frame().ids[progressive.frame().index(i, j)],
                reference.frame.ids[reference.frame.index(i, j)]);
    }
}

TEST(ProgressiveRender, EachLaterPassAddsFourSamplesAndThreadsChangeNothing) {
  const Scene scene = testing::parse(kScene);
  const Accelerator accel(scene);
  ProgressiveRender one, many;
  one.restart(70, 50);
  many.restart(70, 50);
  const Tracer tracer(scene, accel);
  const RayCamera camera(scene.camera);
  for (int pass = 1; pass <= 3; ++pass) {
    one.advance(tracer, camera, passes_budget(3, 1));
    many.advance(tracer, camera, passes_budget(3, 5));
    for (std::size_t k = 0; k < one.frame().samples.size(); ++k)
      ASSERT_EQ(one.frame().samples[k], 1u + 4u * static_cast<unsigned>(pass - 1));
  }
  EXPECT_TRUE(one.done());
  EXPECT_EQ(one.pass(), 3);
  for (std::size_t k = 0; k < one.frame().color_sum.size(); ++k) {
    ASSERT_EQ(one.frame().color_sum[k].x, many.frame().color_sum[k].x) << k;
    ASSERT_EQ(one.frame().color_sum[k].z, many.frame().color_sum[k].z) << k;
  }
  // Done: further calls cast nothing.
  EXPECT_EQ(one.advance(tracer, camera, passes_budget(3, 1)).total(), 0u);
}

TEST(ProgressiveRender, BudgetStopsAfterTheBatchThatSpentIt) {
  const Scene scene = testing::parse(kScene);
  const Accelerator accel(scene);
  ProgressiveRender progressive;
  progressive.restart(70, 50);  // 5 × 4 tiles of 16
  ASSERT_EQ(progressive.tiles().size(), 20u);
  double now = 0;
  ProgressiveRender::Budget budget = passes_budget(2, 3);
  budget.seconds = 0.5;
  budget.clock = [&now] { return now += 1.0; };  // every look at the clock: one second later
  progressive.advance(Tracer(scene, accel), RayCamera(scene.camera), budget);
  EXPECT_EQ(progressive.next_tile(), 6u);  // one batch: 2 tiles per thread
  EXPECT_EQ(progressive.pass(), 0);
  // A clock that stands still never spends the budget: the image completes in one call.
  budget.clock = [] { return 0.0; };
  progressive.advance(Tracer(scene, accel), RayCamera(scene.camera), budget);
  EXPECT_TRUE(progressive.done());
}

TEST(ProgressiveRender, TilesComeCenterFirst) {
  ProgressiveRender progressive;
  progressive.restart(100, 60);
  const auto& tiles = progressive.tiles();
  // The first tile holds the image center; distances from it to tile centers never decrease.
  EXPECT_TRUE(tiles[0].x0 <= 50 && 50 <= tiles[0].x1 && tiles[0].y0 <= 30 && 30 <= tiles[0].y1);
  double last = 0;
  int area = 0;
  for (const Tile& t : tiles) {
    const double d = std::hypot((t.x0 + t.x1) / 2.0 - 50, (t.y0 + t.y1) / 2.0 - 30);
    EXPECT_GE(d, last);
    last = d;
    area += (t.x1 - t.x0) * (t.y1 - t.y0);
  }
  EXPECT_EQ(area, 100 * 60);
}

}  // namespace
}  // namespace cglab::raytrace
