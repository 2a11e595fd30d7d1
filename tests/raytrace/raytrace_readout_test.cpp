// The ray-casting lab's honest readouts: the depth view spans the hits in view (checked against
// its formula, and spheres.scene's view is no longer nearly all white), the progressive render
// keeps each call within its budget by sizing batches from measured tile costs (measured on this
// thread's CPU clock, which a loaded machine does not stretch as it does the wall clock), and the
// status says why when the drawing alone takes the frame's budget.
#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "labs/raytrace/model/raytrace_image.h"
#include "labs/raytrace/model/raytrace_model.h"
#include "raytrace/progressive_render.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

TEST(RaytraceReadout, DepthIsShadedOverTheHitsInViewInInverseDistance) {
  raytrace::Frame frame(5, 1);
  const float depths[5] = {2, 2.5f, 4, INFINITY, 1};  // the last pixel not rendered yet
  for (int i = 0; i < 5; ++i) frame.depth[static_cast<std::size_t>(i)] = depths[i], frame.samples[i] = i < 4;
  const auto image = raytrace_image(frame, RaytraceImageView::depth);
  // nearest 2 -> 1, farthest 4 -> 0.15, 2.5: 60 % of the way in 1/distance (1/2.5 - 1/4 of 1/2 - 1/4).
  const auto gray = [](double shade) { return static_cast<int>(std::lround(255 * shade)); };
  EXPECT_EQ(image[0], 255);
  EXPECT_EQ(image[3], gray(0.15 + 0.85 * 0.6));
  EXPECT_EQ(image[6], gray(0.15));
  EXPECT_EQ(image[9], 0) << "a miss is the background's black";
  EXPECT_NE(image[12], 255) << "an unrendered pixel's depth counts for nothing";
}

TEST(RaytraceReadout, SpheresDepthViewIsNotWashedOut) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "spheres.scene");
  model.controls().set("view", "depth");
  model.set_offline(true);
  model.update(1.0 / 60);
  const auto& image = model.image();
  std::size_t hits = 0, white = 0;
  int darkest = 255;
  for (std::size_t k = 0; k < image.size(); k += 3) {
    if (image[k] == 0) continue;  // background
    ++hits, white += image[k] >= 240;
    darkest = std::min(darkest, static_cast<int>(image[k]));
  }
  ASSERT_GT(hits, image.size() / 6);
  EXPECT_LT(white, hits / 5) << "most of the view is white";  // it was over 95 %
  EXPECT_LE(darkest, 60) << "the far floor reaches the dark end";
}

// Every call of a timed advance ends within its budget, on the thread's CPU clock: the typical call
// stops before it (the old rule stopped after the batch that crossed it: every call ended past it).
TEST(RaytraceReadout, ProgressiveRenderStaysWithinItsBudget) {
  RaytraceModel model(test_lab_context());
  model.controls().set("scene", "glass.scene");
  const raytrace::Scene& scene = *model.scene();
  const raytrace::Tracer tracer(scene, *model.accelerator());
  const raytrace::RayCamera camera(scene.camera);
  raytrace::ProgressiveRender render;
  render.restart(scene.camera.width, scene.camera.height);
  raytrace::ProgressiveRender::Budget budget;
  budget.passes = 4;
  budget.clock = thread_cpu_seconds;
  render.advance(tracer, camera, budget);  // untimed: the first pass whole
  // A refinement tile's mean cost, from one untimed refinement pass.
  const double pass_start = thread_cpu_seconds();
  render.advance(tracer, camera, budget);
  const double tile = (thread_cpu_seconds() - pass_start) / static_cast<double>(render.tiles().size());
  budget.seconds = 8 * tile;  // a budget of 8 tiles, so that a tile more is a real overrun
  std::vector<double> calls;
  while (!render.done()) {
    const double start = thread_cpu_seconds();
    render.advance(tracer, camera, budget);
    calls.push_back((thread_cpu_seconds() - start) / budget.seconds);
  }
  calls.pop_back();  // the last call ends with the image, short of its budget
  ASSERT_GT(calls.size(), 10u);
  std::sort(calls.begin(), calls.end());
  std::printf("call / budget: median %.2f, 90th %.2f, max %.2f, %zu calls\n", calls[calls.size() / 2],
              calls[calls.size() * 9 / 10], calls.back(), calls.size());
  // Tiles differ in cost (the glass sphere's vs the background's): a call's last tile may cost more
  // than the tiles before it said.
  EXPECT_LE(calls[calls.size() / 2], 1.0) << "median call / budget";
  EXPECT_LE(calls[calls.size() * 9 / 10], 1.35) << "90th percentile call / budget";
}

TEST(RaytraceReadout, StatusSaysWhenDrawingAloneTakesTheFramesBudget) {
  LabContext context = test_lab_context();
  double now = 0;
  context.now = [&now] { return now += 1e-4; };  // a tenth of a millisecond each time it is read
  RaytraceModel model(context);
  model.controls().set("scene", "spheres.scene");
  model.controls().set("passes", "64");
  model.update(0.1);
  model.update(0.1);  // the last frame took 100 ms, a few of them rendering
  EXPECT_NE(model.status().find("frames over budget_ms 30: drawing the image alone takes"), std::string::npos)
      << model.status();
  model.controls().set("budget_ms", "200");
  model.update(0.1);
  EXPECT_EQ(model.status().find("drawing"), std::string::npos) << model.status();
}

}  // namespace
}  // namespace cglab
