// particles/curve_animation.h: the curve moves the emitter and the attractor and scales
// the user's k1 by c(t) / mean|c_i|; over one loop of the closed curve the animated k1 averages the
// user's k1 — checked by integrating the contract's Bézier segments (Bernstein form, written out
// here) numerically, not through src/curves.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "particles/curve_animation.h"

namespace cglab::particles {
namespace {

// Column 6 of the docs/reference.md, "Curves" segment i at t: P1 = m_i, P2 = m_i/3 + 2p/3,
// P3 = m_(i+1)/3 + 2p/3, P4 = m_(i+1), p = p_(i+1), in Bernstein form.
double column6(const std::vector<std::vector<double>>& sets, std::size_t i, double t) {
  const std::size_t n = sets.size();
  const double p0 = sets[i][6], p1 = sets[(i + 1) % n][6], p2 = sets[(i + 2) % n][6];
  const double m0 = (p0 + p1) / 2, m1 = (p1 + p2) / 2;
  const double b[4] = {m0, m0 / 3 + 2 * p1 / 3, m1 / 3 + 2 * p1 / 3, m1};
  const double s = 1 - t;
  return s * s * s * b[0] + 3 * s * s * t * b[1] + 3 * s * t * t * b[2] + t * t * t * b[3];
}

const std::vector<std::vector<double>> kSets = {
    {-2, 0, 0, 2, 1, 0, 10}, {-1, 1, 1, 1, 2, -1, 40}, {0, 0, 2, -1, 1, -2, 25}, {1, 1, 1, -2, 0, 0, 5}};

TEST(ParticlesCurveAnimation, ReferenceIsTheMeanMagnitudeOfTheK1Column) {
  EXPECT_DOUBLE_EQ(k1_curve_reference(kSets), (10 + 40 + 25 + 5) / 4.0);
  EXPECT_DOUBLE_EQ(k1_curve_reference({{1, 2, 3, 4, 5, 6, -6}, {1, 2, 3, 4, 5, 6, 2}, {1, 2, 3, 4, 5, 6, 1}}), 3.0);
  EXPECT_DOUBLE_EQ(k1_curve_reference({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}), 1.0);  // no k1 column
}

TEST(ParticlesCurveAnimation, SampleMovesEmitterAndAttractorAndScalesTheUsersK1) {
  ParticleParameters p;
  const std::vector<double> sample{1, 2, 3, 4, 5, 6, 30};
  apply_curve_sample(sample, 20, 80, p);
  EXPECT_EQ(p.emitter, Vec3d(1, 2, 3));
  EXPECT_EQ(p.attractor, Vec3d(4, 5, 6));
  EXPECT_DOUBLE_EQ(p.k1, 80 * 30 / 20.0);
  apply_curve_sample(sample, 20, 0, p);
  EXPECT_EQ(p.k1, 0.0);  // k1 = 0 switches the attractor off whatever the curve does
  apply_curve_sample(sample, 20, -10, p);
  EXPECT_DOUBLE_EQ(p.k1, -15.0);  // a repeller stays a repeller
  // Fewer columns: what is missing stays as it was; k1 is the user's.
  ParticleParameters q;
  const Vec3d attractor = q.attractor;
  apply_curve_sample(std::vector<double>{7, 8, 9}, 1, 12, q);
  EXPECT_EQ(q.emitter, Vec3d(7, 8, 9));
  EXPECT_EQ(q.attractor, attractor);
  EXPECT_EQ(q.k1, 12.0);
}

TEST(ParticlesCurveAnimation, AnimatedK1AveragesTheUsersK1OverOneLoop) {
  const double reference = k1_curve_reference(kSets), user = 55;
  double integral = 0, low = INFINITY, high = -INFINITY;
  constexpr int kSteps = 2000;  // Simpson's rule per segment: exact for cubics
  for (std::size_t i = 0; i < kSets.size(); ++i)
    for (int j = 0; j <= kSteps; ++j) {
      const double t = static_cast<double>(j) / kSteps;
      ParticleParameters p;
      std::vector<double> sample = kSets[0];
      sample[6] = column6(kSets, i, t);
      apply_curve_sample(sample, reference, user, p);
      const double weight = (j == 0 || j == kSteps) ? 1 : (j % 2 ? 4 : 2);
      integral += weight * p.k1 / (3.0 * kSteps);
      low = std::min(low, p.k1), high = std::max(high, p.k1);
    }
  EXPECT_NEAR(integral / static_cast<double>(kSets.size()), user, 1e-9);
  EXPECT_LT(low, 0.5 * user);  // and it is animated: 10 … 40 around a mean of 20
  EXPECT_GT(high, 1.5 * user);
}

}  // namespace
}  // namespace cglab::particles
