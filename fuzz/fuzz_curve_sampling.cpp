// Fuzz target for curve sampling (a constant curve of 1e308 once printed -nan): whatever
// curve file parse_curve_text accepts, `cglab curve sample` must print only finite numbers, by
// direct evaluation and by forward differences alike, and every sample must lie in the box of
// the curve's values (a Bézier segment stays in the convex hull of its geometry, whose points are
// averages of the values), up to the rounding of the methods.
#include <algorithm>
#include <cmath>

#include "curves/bezier_curve.h"
#include "curves/curve_file.h"
#include "curves/forward_differences.h"
#include "fuzz_support.h"

using namespace cglab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int steps = 1 + data[0] % 16;  // the first byte picks --steps
  const std::string_view text = fuzz::as_text(data + 1, size - 1);
  curves::ValueSets sets;
  if (!fuzz::expect_success_or_refusal(text, "fuzz.curve",
                                       [&] { sets = curves::parse_curve_text("fuzz.curve", std::string(text)); }))
    return 0;
  const curves::BezierCurve curve(sets);
  const std::size_t dimension = curve.dimension();
  std::vector<double> lo(dimension, INFINITY), hi(dimension, -INFINITY);
  for (const auto& set : sets)
    for (std::size_t k = 0; k < dimension; ++k) lo[k] = std::min(lo[k], set[k]), hi[k] = std::max(hi[k], set[k]);
  std::vector<double> value(dimension);
  curves::ForwardDifferences differences;
  for (std::size_t s = 0; s < curve.segment_count(); ++s) {
    differences.start(curve.coefficients(s), steps);
    for (int j = 0; j <= steps; ++j) {
      curve.evaluate(s, static_cast<double>(j) / steps, value);
      const auto forward = differences.value();
      for (std::size_t k = 0; k < dimension; ++k) {
        fuzz::require(std::isfinite(value[k]) && std::isfinite(forward[k]), "a curve sample is not finite");
        // Both methods round: allow a few units of the largest magnitude involved.
        const double slack = 64 * 2.3e-16 * std::max({std::abs(lo[k]), std::abs(hi[k]), 1e-300}) * (1 + steps);
        fuzz::require(value[k] >= lo[k] - slack && value[k] <= hi[k] + slack,
                      "a direct sample lies outside the values' box");
        fuzz::require(forward[k] >= lo[k] - slack * steps && forward[k] <= hi[k] + slack * steps,
                      "a forward-difference sample lies outside the values' box");
      }
      if (j < steps) differences.advance();
    }
  }
  return 0;
}
