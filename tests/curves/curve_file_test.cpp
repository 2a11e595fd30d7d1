// Curve file reading: values, comments, physical line numbers, and every refusal with FILE:LINE.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "curves/curve_file.h"

namespace cglab::curves {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_curve_text("c.curve", text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CurvesFile, ReadsSetsSkippingCommentsAndBlankLines) {
  const ValueSets s = parse_curve_text("c.curve", "# header\n1 2\n\n3 4 # trailing\n  5\t6\n");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1], (std::vector<double>{3, 4}));
  EXPECT_EQ(s[2], (std::vector<double>{5, 6}));
}

TEST(CurvesFile, RefusesBadFilesWithFileAndPhysicalLine) {
  EXPECT_EQ(error_of("1 2\n# c\n3\n4 5\n"), "c.curve:3: expected 2 numbers (as on line 1), found 1");
  EXPECT_EQ(error_of("1 2\n3 4\n5 nan\n"), "c.curve:3: expected a value (a finite number), found 'nan'");
  EXPECT_EQ(error_of("1 2\n3 inf\n5 6\n"), "c.curve:2: expected a value (a finite number), found 'inf'");
  EXPECT_EQ(error_of("1 2\n3 1e999\n5 6\n"), "c.curve:2: expected a value (a finite number), found '1e999'");
  EXPECT_EQ(error_of("1 2\n\n3 4x\n5 6\n"), "c.curve:3: expected a value (a finite number), found '4x'");
  EXPECT_EQ(error_of("1 2\n\n3 4\n"), "c.curve:3: a curve needs at least 3 sets of values (one a line), found 2");
  EXPECT_EQ(error_of("# nothing\n"), "c.curve:1: a curve needs at least 3 sets of values (one a line), found 0");
}

TEST(CurvesFile, FormatRoundTripsExactly) {
  const ValueSets s = {{0.1, -1e-300}, {1.0 / 3, 2e10}, {5, 6}};
  EXPECT_EQ(parse_curve_text("r", format_curve_text(s, "x")), s);
}

TEST(CurvesFile, ShippedSampleHasSixSetsVaryingEveryDegreeOfFreedom) {
  const ValueSets s = read_curve_file(std::string(CGLAB_SOURCE_DIR) + "/assets/curves/particles_animation.curve");
  ASSERT_GE(s.size(), 6u);
  ASSERT_EQ(s.front().size(), 7u);  // emitter xyz, attractor xyz, k1
  for (std::size_t k = 0; k < 7; ++k) {
    double lo = s[0][k], hi = s[0][k];
    for (const auto& set : s) lo = std::min(lo, set[k]), hi = std::max(hi, set[k]);
    EXPECT_GT(hi - lo, 0.5) << "column " << k;
  }
}

}  // namespace
}  // namespace cglab::curves
