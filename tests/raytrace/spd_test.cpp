// SPD statistics (SPD-Readme.txt's published table): rendering by the SPD testing procedure
// (--spd) must count eye hits, reflection, refraction and shadow rays within 10 % of the table.
// The scenes are generated in memory by spd/ (our SPD generators), so this runs in a
// bare clone; only the check that SPD's own file renders the same needs SPD's own files
// (tests/support/spd_reference.h) and skips without them. Each scene is about 1.4 M rays (tetra 0.3 M, gears 3 M); the
// table is quoted in docs/raytrace-scenes.md.
#include <gtest/gtest.h>

#include "core/text_input.h"
#include "raytrace/accelerator.h"
#include "raytrace/nff_parser.h"
#include "raytrace/renderer.h"
#include "spd/nff_statements.h"
#include "support/spd_reference.h"

using namespace cglab;
using namespace cglab::raytrace;

namespace {

// One column of SPD-Readme.txt's "Database Analysis" table.
struct Published {
  const char* name;
  double eye_hits, reflect, refract, shadow;
};

void expect_within_10_percent(std::uint64_t measured, double published, const std::string& what) {
  if (published == 0)
    EXPECT_EQ(measured, 0u) << what;
  else
    EXPECT_NEAR(static_cast<double>(measured), published, 0.10 * published) << what;
}

Scene generated_scene(const char* name) {
  TextInput input = TextInput::from_string(std::string(name) + ".nff",
                                           cglab::testing::generate_spd(name, spd::find_generator(name)->default_size));
  return parse_nff(input);
}

RenderResult render_spd(const Scene& scene) {
  const Accelerator accel(scene);
  RenderOptions options;
  options.spd = true;
  options.threads = 2;
  return render(scene, accel, options);
}

}  // namespace

class SpdStatistics : public ::testing::TestWithParam<Published> {};

TEST_P(SpdStatistics, CountsMatchPublishedTable) {
  const Published& p = GetParam();
  const RenderResult r = render_spd(generated_scene(p.name));
  EXPECT_EQ(r.stats.eye_rays, 513u * 513u);  // exact: one ray per pixel corner
  EXPECT_EQ(r.frame.width, 512);
  expect_within_10_percent(r.stats.eye_hits, p.eye_hits, std::string(p.name) + " eye hit rays");
  expect_within_10_percent(r.stats.reflect_rays, p.reflect, std::string(p.name) + " reflect rays");
  expect_within_10_percent(r.stats.refract_rays, p.refract, std::string(p.name) + " refract rays");
  expect_within_10_percent(r.stats.shadow_rays, p.shadow, std::string(p.name) + " shadow rays");
}

INSTANTIATE_TEST_SUITE_P(RaytraceSpd, SpdStatistics,
                         ::testing::Values(Published{"balls", 263169, 175095, 0, 954368},
                                           Published{"gears", 245086, 304643, 207564, 2246955},
                                           Published{"mount", 173125, 354769, 354769, 412922},
                                           Published{"teapot", 161120, 225248, 0, 407656},
                                           Published{"rings", 263169, 315236, 0, 1085002},
                                           Published{"tetra", 49788, 0, 0, 46112},
                                           Published{"tree", 169836, 0, 0, 1097419}),
                         [](const ::testing::TestParamInfo<Published>& info) { return std::string(info.param.name); });

// SPD's own tetra.nff, where present (spd_reference.h), loads and renders exactly like the generated one.
TEST(RaytraceSpd, SpdsOwnTetraFileRendersLikeTheGeneratedScene) {
  const auto path = cglab::testing::spd_reference_file("tetra");
  if (!path) GTEST_SKIP() << cglab::testing::kNoSpdReference;
  const Scene theirs = read_nff_file(*path), ours = generated_scene("tetra");
  ASSERT_EQ(theirs.triangles.size(), 4096u);
  EXPECT_EQ(ours.triangles.size(), theirs.triangles.size());
  const RenderResult a = render_spd(theirs), b = render_spd(ours);
  EXPECT_EQ(a.stats.eye_hits, b.stats.eye_hits);
  EXPECT_EQ(a.stats.shadow_rays, b.stats.shadow_rays);
  EXPECT_EQ(a.frame.color_sum, b.frame.color_sum);
}
