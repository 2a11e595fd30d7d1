// The curve explainer's numbers (src/curves/bezier_construction.h) against independent
// computations: de Casteljau's last level against Bernstein's closed form, its t = ½ levels as
// midpoints by hand, and the forward-differences table's columns against finite differences of
// the polynomial evaluated directly, with its difference column recomputed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "curves/bezier_construction.h"

namespace cglab::curves {
namespace {

const ValueSets kInputs = {{0, 0, 1}, {4, 0, -2}, {4, 6, 3}, {-1, 5, 0.5}};

// Bernstein form of a cubic with control rows g: Σ C(3,k) t^k (1−t)^(3−k) g_k.
double bernstein(const FourRows& g, std::size_t column, double t) {
  const double s = 1 - t;
  return s * s * s * g[0][column] + 3 * s * s * t * g[1][column] + 3 * s * t * t * g[2][column] +
         t * t * t * g[3][column];
}

TEST(BezierConstruction, LastLevelIsTheCurvePointAndEachLevelHasOneFewerPoint) {
  const BezierCurve curve(kInputs);
  for (std::size_t segment = 0; segment < curve.segment_count(); ++segment)
    for (const double t : {0.0, 0.2, 0.5, 0.73, 1.0}) {
      const auto levels = de_casteljau(curve.geometry(segment), t);
      for (std::size_t level = 0; level < 4; ++level) ASSERT_EQ(levels[level].size(), 4 - level);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(levels[3][0][k], bernstein(curve.geometry(segment), k, t), 1e-12);
    }
}

TEST(BezierConstruction, AtOneHalfEveryLevelIsTheMidpointsOfTheOneAbove) {
  const FourRows g = {std::vector<double>{0, 0}, {2, 4}, {6, 4}, {8, 0}};
  const auto levels = de_casteljau(g, 0.5);
  EXPECT_EQ(levels[1][0], (std::vector<double>{1, 2}));
  EXPECT_EQ(levels[1][1], (std::vector<double>{4, 4}));
  EXPECT_EQ(levels[1][2], (std::vector<double>{7, 2}));
  EXPECT_EQ(levels[2][0], (std::vector<double>{2.5, 3}));
  EXPECT_EQ(levels[2][1], (std::vector<double>{5.5, 3}));
  EXPECT_EQ(levels[3][0], (std::vector<double>{4, 3}));
}

TEST(BezierConstruction, ForwardDifferenceTableColumnsAreFiniteDifferencesOfTheCurve) {
  const BezierCurve curve(kInputs);
  constexpr int kSteps = 40;
  const auto rows = forward_difference_table(curve, 2, kSteps, 10, 14);
  ASSERT_EQ(rows.size(), 5u);
  const auto q = [&](int j, std::size_t k) { return bernstein(curve.geometry(2), k, static_cast<double>(j) / kSteps); };
  for (const auto& row : rows) {
    const int j = row.step;
    EXPECT_DOUBLE_EQ(row.t, static_cast<double>(j) / kSteps);
    double worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(row.forward[k], q(j, k), 1e-12);
      EXPECT_NEAR(row.direct[k], q(j, k), 1e-12);
      // Δf_j = f_(j+1) − f_j, Δ²f_j and Δ³f_j likewise, from the curve itself.
      EXPECT_NEAR(row.deltas[0][k], q(j + 1, k) - q(j, k), 1e-11);
      EXPECT_NEAR(row.deltas[1][k], q(j + 2, k) - 2 * q(j + 1, k) + q(j, k), 1e-11);
      EXPECT_NEAR(row.deltas[2][k], q(j + 3, k) - 3 * q(j + 2, k) + 3 * q(j + 1, k) - q(j, k), 1e-11);
      worst = std::max(worst, std::abs(row.forward[k] - row.direct[k]));
    }
    EXPECT_EQ(row.difference, worst);
  }
  EXPECT_EQ(rows.front().step, 10);
  EXPECT_EQ(forward_difference_table(curve, 0, kSteps, -5, 2).front().step, 0);  // clamped
  EXPECT_EQ(forward_difference_table(curve, 0, kSteps, 38, 99).back().step, kSteps);
}

}  // namespace
}  // namespace cglab::curves
