// The closed Bézier curve against independent computations: the spec's control points evaluated
// by de Casteljau (not the monomial form), the midpoints, the analytic joint tangents, and
// forward differences against direct evaluation (Assignment 5 Part II).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "curves/bezier_curve.h"
#include "curves/curve_walker.h"
#include "curves/forward_differences.h"

namespace cglab::curves {
namespace {

ValueSets random_sets(std::uint64_t seed, std::size_t n, std::size_t dim, double scale, double offset) {
  Rng rng(seed);
  ValueSets sets(n, std::vector<double>(dim));
  for (auto& s : sets)
    for (auto& v : s) v = offset + rng.uniform(-scale, scale);
  return sets;
}

// De Casteljau on the four control points written straight from the spec's formulas.
std::vector<double> de_casteljau(const ValueSets& p, std::size_t i, double t) {
  const std::size_t n = p.size(), j = (i + 1) % n, k = (i + 2) % n;
  std::vector<double> out(p[0].size());
  for (std::size_t d = 0; d < out.size(); ++d) {
    const double m0 = (p[i][d] + p[j][d]) / 2, m1 = (p[j][d] + p[k][d]) / 2;
    double c[4] = {m0, m0 / 3 + 2 * p[j][d] / 3, m1 / 3 + 2 * p[j][d] / 3, m1};
    for (int level = 3; level > 0; --level)
      for (int q = 0; q < level; ++q) c[q] = (1 - t) * c[q] + t * c[q + 1];
    out[d] = c[0];
  }
  return out;
}

double max_abs(const ValueSets& sets) {
  double m = 0;
  for (const auto& s : sets)
    for (double v : s) m = std::max(m, std::abs(v));
  return m;
}

TEST(CurvesBezier, MonomialFormEqualsDeCasteljauOfTheSpecControlPoints) {
  const ValueSets p = random_sets(7, 6, 5, 3.0, 0.0);
  const BezierCurve curve(p);
  ASSERT_EQ(curve.segment_count(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const auto q = curve.evaluate(i, t), r = de_casteljau(p, i, t);
      for (std::size_t d = 0; d < 5; ++d) EXPECT_NEAR(q[d], r[d], 1e-12) << "segment " << i << " t " << t;
    }
}

TEST(CurvesBezier, GeometryRowsAreTheSpecsConstruction) {
  const ValueSets p = {{0, 0}, {3, 0}, {3, 6}};
  const BezierCurve curve(p);
  // Segment 0: m0 = (1.5, 0), p1 = (3, 0), m1 = (3, 3).
  const FourRows g = curve.geometry(0);
  EXPECT_EQ(g[0], (std::vector<double>{1.5, 0}));
  EXPECT_NEAR(g[1][0], 0.5 + 2.0, 1e-15);
  EXPECT_NEAR(g[1][1], 0.0, 1e-15);
  EXPECT_NEAR(g[2][0], 1.0 + 2.0, 1e-15);
  EXPECT_NEAR(g[2][1], 1.0, 1e-15);
  EXPECT_EQ(g[3], (std::vector<double>{3, 3}));
}

TEST(CurvesBezier, PassesThroughEveryMidpointAndIsC1AtTheJoints) {
  const ValueSets p = random_sets(11, 7, 3, 5.0, 1.0);
  const BezierCurve curve(p);
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n, after = (i + 2) % n;
    const auto start = curve.evaluate(i, 0.0), end = curve.evaluate(i, 1.0);
    const auto next_start = curve.evaluate(next, 0.0);
    const auto out_tangent = curve.derivative(i, 1.0), in_tangent = curve.derivative(next, 0.0);
    for (std::size_t d = 0; d < 3; ++d) {
      EXPECT_NEAR(start[d], (p[i][d] + p[next][d]) / 2, 1e-12);
      EXPECT_NEAR(end[d], (p[next][d] + p[after][d]) / 2, 1e-12);
      EXPECT_NEAR(end[d], next_start[d], 1e-12);
      // Both one-sided tangents at m_(i+1) are p_(i+2) - p_(i+1) (3·(P4 - P3) and 3·(P2 - P1)).
      EXPECT_NEAR(out_tangent[d], p[after][d] - p[next][d], 1e-12);
      EXPECT_NEAR(in_tangent[d], p[after][d] - p[next][d], 1e-12);
    }
  }
}

TEST(CurvesBezier, RefusesFewerThanThreeSetsOrRaggedSets) {
  EXPECT_THROW(BezierCurve(ValueSets{{1}, {2}}), cglab::Error);
  EXPECT_THROW(BezierCurve(ValueSets{{1, 2}, {2, 3}, {4}}), cglab::Error);
}

TEST(CurvesForwardDifferences, MatchDirectEvaluationWithin1e9Relative) {
  for (double offset : {0.0, 1e3, -1e6}) {
    const ValueSets p = random_sets(3, 8, 4, 10.0, offset);
    const BezierCurve curve(p);
    const double scale = std::max(1.0, max_abs(p));
    for (int steps : {1, 2, 3, 10, 97, 1000}) {
      ForwardDifferences fd;
      double worst = 0;
      for (std::size_t s = 0; s < curve.segment_count(); ++s) {
        fd.start(curve.coefficients(s), steps);
        for (int j = 0; j <= steps; ++j) {
          const auto direct = curve.evaluate(s, static_cast<double>(j) / steps);
          for (std::size_t d = 0; d < 4; ++d) worst = std::max(worst, std::abs(fd.value()[d] - direct[d]) / scale);
          if (j < steps) fd.advance();
        }
      }
      EXPECT_LT(worst, 1e-9) << "K = " << steps << " offset " << offset;
    }
  }
}

TEST(CurvesForwardDifferences, ReproduceACubicExactlyRepresentable) {
  // f(t) = 8t³ - 4t² + 2t + 1 at K = 4: every difference is a dyadic rational, so exact.
  FourRows c = {std::vector<double>{8}, std::vector<double>{-4}, std::vector<double>{2}, std::vector<double>{1}};
  ForwardDifferences fd;
  fd.start(c, 4);
  for (int j = 0; j <= 4; ++j) {
    const double t = j / 4.0;
    EXPECT_EQ(fd.value()[0], 8 * t * t * t - 4 * t * t + 2 * t + 1);
    if (j < 4) fd.advance();
  }
}

TEST(CurvesWalker, LoopsThroughEverySegmentAndBothMethodsAgree) {
  const ValueSets p = random_sets(5, 4, 2, 2.0, 0.0);
  const BezierCurve curve(p);
  CurveWalker forward(curve, 10, Method::Forward), direct(curve, 10, Method::Direct);
  // With the joint skipped, one lap is 4 segments × 10 steps, and the walker returns to m_0.
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(forward.segment(), direct.segment());
    EXPECT_EQ(forward.t(), direct.t());
    EXPECT_EQ(forward.segment(), static_cast<std::size_t>(i / 10));
    EXPECT_EQ(forward.step(), i % 10);
    for (std::size_t d = 0; d < 2; ++d) EXPECT_NEAR(forward.value()[d], direct.value()[d], 1e-12);
    forward.advance(), direct.advance();
  }
  EXPECT_EQ(forward.segment(), 0u);
  EXPECT_EQ(forward.step(), 0);
  EXPECT_NEAR(forward.value()[0], (p[0][0] + p[1][0]) / 2, 1e-12);
  EXPECT_EQ(steps_for_increment(0.01), 100);
  EXPECT_EQ(steps_for_increment(3.0), 1);
}

}  // namespace
}  // namespace cglab::curves
