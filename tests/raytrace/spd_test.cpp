// SPD statistics (SPD-Readme.txt's published table): rendering by the SPD testing procedure
// (--spd) must count eye hits, reflection, refraction and shadow rays within 10 % of the table.
// Only the cheapest scene runs here (tetra: 263169 eye rays, one light); the others are
// measured in the report (docs/raytrace-scenes.md).
#include <gtest/gtest.h>

#include "raytrace/accelerator.h"
#include "raytrace/nff_parser.h"
#include "raytrace/renderer.h"

using namespace cglab::raytrace;

namespace {

void expect_within_10_percent(std::uint64_t measured, double published, const char* what) {
  EXPECT_NEAR(static_cast<double>(measured), published, 0.10 * published) << what;
}

}  // namespace

TEST(raytrace_spd, TetraCountsMatchPublishedTable) {
  const Scene scene = read_nff_file(CGLAB_SOURCE_DIR "/../shared/scenes/spd/tetra.nff");
  ASSERT_EQ(scene.triangles.size(), 4096u);
  const Accelerator accel(scene);
  RenderOptions options;
  options.spd = true;
  options.threads = 2;
  const RenderResult r = render(scene, accel, options);
  EXPECT_EQ(r.stats.eye_rays, 513u * 513u);  // exact: one ray per pixel corner
  EXPECT_EQ(r.frame.width, 512);
  expect_within_10_percent(r.stats.eye_hits, 49788, "eye hit rays");
  expect_within_10_percent(r.stats.shadow_rays, 46112, "shadow rays");
  EXPECT_EQ(r.stats.reflect_rays, 0u);
  EXPECT_EQ(r.stats.refract_rays, 0u);
}
