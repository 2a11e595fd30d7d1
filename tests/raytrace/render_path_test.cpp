// The render path's shortcuts (raytrace/renderer.h, tracer.h): a frame keeps only the channels
// asked for, and an ambient-only hit is shaded from its owner alone. Each checked against an
// independent computation: ids against brute-force closest hits, colors against ka·Ia worked out
// here and against the recording tracer (explain_eye: the general shading code, which takes no
// shortcut).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "raytrace/accelerator.h"
#include "raytrace/camera.h"
#include "raytrace/progressive_render.h"
#include "raytrace/ray_explanation.h"
#include "raytrace/renderer.h"

namespace cglab::raytrace {
namespace {

// n overlapping random spheres in [−1, 1]³, each with one of `materials` ambient-only materials
// (ka differing per material), seen from (0, 0, 4) at 48×40, ambient light (0.5, 0.75, 1); with
// `mirrors`, every third material also reflects (the shortcut must not apply to those).
Scene ambient_cloud(int n, bool mirrors) {
  Scene s;
  Rng rng(7);
  for (int m = 0; m < 6; ++m) {
    Material material;
    material.ka = {0.1 * (m + 1), 0.05 * m, 1 - 0.1 * m};
    if (mirrors && m % 3 == 0) material.reflect = 0.5;
    s.materials.push_back(material);
  }
  for (int i = 0; i < n; ++i)
    s.spheres.push_back({{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)},
                         rng.uniform(0.05, 0.3),
                         ++s.object_count,
                         static_cast<std::uint32_t>(i % 6)});
  s.ambient = {0.5, 0.75, 1};
  s.background = {0.2, 0.1, 0};
  s.camera.width = 48, s.camera.height = 40;
  s.camera.left = s.camera.bottom = -0.4;
  s.camera.right = s.camera.top = 0.4;
  s.camera.near = 1;
  s.camera.eye = {0, 0, 4};
  s.camera.center = {0, 0, 0};
  return s;
}

RenderResult render_with(const Scene& scene, const Accelerator& accel, bool ids, int threads = 1) {
  RenderOptions options;
  options.threads = threads;
  options.ids = ids;
  return render(scene, accel, options);
}

TEST(RaytraceRenderPath, AmbientOnlyHitsAreKaTimesIaOfTheBruteForceClosestObject) {
  const Scene scene = ambient_cloud(300, false);
  const Accelerator accel(scene);
  const RenderResult r = render_with(scene, accel, true);
  const RayCamera camera(scene.camera);
  int hits = 0;
  for (int j = 0; j < scene.camera.height; ++j)
    for (int i = 0; i < scene.camera.width; ++i) {
      const Ray ray = camera.ray(i, j);
      const Hit hit = accel.closest_brute_force(ray);
      const std::size_t px = r.frame.index(i, j);
      Vec3d expected = scene.background;
      std::uint32_t id = 0;
      if (hit.found()) {
        const SurfacePoint sp = accel.surface(ray, hit);
        id = sp.object;
        const Material& m = scene.materials[scene.spheres[id - 1].material];
        expected = {m.ka.x * 0.5, m.ka.y * 0.75, m.ka.z * 1};
        ++hits;
      }
      ASSERT_EQ(r.frame.ids[px], id) << "pixel " << i << "," << j;
      ASSERT_EQ(r.frame.color(i, j), expected) << "pixel " << i << "," << j;
    }
  EXPECT_GT(hits, scene.camera.width * scene.camera.height / 2);
  EXPECT_EQ(r.stats.eye_hits, static_cast<std::uint64_t>(hits));
  EXPECT_EQ(r.stats.shadow_rays + r.stats.reflect_rays + r.stats.refract_rays, 0u);
}

TEST(RaytraceRenderPath, MirrorsAmongAmbientOnlyMaterialsStillReflectAsTheGeneralShadingDoes) {
  const Scene scene = ambient_cloud(200, true);
  const Accelerator accel(scene);
  const RenderResult r = render_with(scene, accel, true);
  const Tracer tracer(scene, accel);
  const RayCamera camera(scene.camera);
  std::uint64_t reflected = 0;
  for (int j = 0; j < scene.camera.height; ++j)
    for (int i = 0; i < scene.camera.width; ++i) {
      RayNode root;
      RayStats stats;
      const Vec3d color = tracer.explain_eye(camera.ray(i, j), root, stats);
      reflected += stats.reflect_rays;
      ASSERT_EQ(r.frame.color(i, j), color) << "pixel " << i << "," << j;
      ASSERT_EQ(r.frame.ids[r.frame.index(i, j)], root.hit ? root.object : 0u) << "pixel " << i << "," << j;
    }
  EXPECT_GT(reflected, 0u);
  EXPECT_EQ(r.stats.reflect_rays, reflected);
}

TEST(RaytraceRenderPath, FrameKeepsOnlyTheChannelsAskedForAndTheColorsDoNotChange) {
  const Scene scene = ambient_cloud(100, true);
  const Accelerator accel(scene);
  const RenderResult with_ids = render_with(scene, accel, true), without = render_with(scene, accel, false, 2);
  const std::size_t n = static_cast<std::size_t>(scene.camera.width) * static_cast<std::size_t>(scene.camera.height);
  EXPECT_EQ(with_ids.frame.ids.size(), n);
  EXPECT_TRUE(without.frame.ids.empty());
  EXPECT_TRUE(with_ids.frame.normals.empty() && with_ids.frame.depth.empty());
  EXPECT_EQ(with_ids.frame.color_sum, without.frame.color_sum);
  // The lab's frame keeps all three, and its first pass records what the eye ray saw.
  ProgressiveRender progressive;
  progressive.restart(scene.camera.width, scene.camera.height);
  const Tracer tracer(scene, accel);
  progressive.advance(tracer, RayCamera(scene.camera), {});
  const Frame& lab = progressive.frame();
  ASSERT_EQ(lab.normals.size(), n);
  ASSERT_EQ(lab.depth.size(), n);
  EXPECT_EQ(lab.ids, with_ids.frame.ids);
  EXPECT_EQ(lab.color_sum, with_ids.frame.color_sum);
  const RayCamera camera(scene.camera);
  for (int j = 0; j < scene.camera.height; ++j)
    for (int i = 0; i < scene.camera.width; ++i) {
      const Ray ray = camera.ray(i, j);
      const Hit hit = accel.closest_brute_force(ray);
      const std::size_t px = lab.index(i, j);
      if (!hit.found()) {
        ASSERT_TRUE(std::isinf(lab.depth[px]));
        continue;
      }
      const SurfacePoint sp = accel.surface(ray, hit);
      ASSERT_FLOAT_EQ(lab.depth[px], static_cast<float>(hit.t * length(ray.direction)));
      ASSERT_NEAR(dot(Vec3d(lab.normals[px]), sp.geometric_normal), 1.0, 1e-6);  // the sphere's outer normal
    }
}

}  // namespace
}  // namespace cglab::raytrace
