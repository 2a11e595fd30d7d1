// What the particles lab's curve explainer shows (Assignment 5 Part II): how one
// point of a cubic Bézier segment comes about, three ways.
//   - de Casteljau's construction at t: the four control points, then the points a fraction t of
//     the way along each leg (three), along those (two), and along that last leg: Q(t). At t = ½
//     this is the midpoint construction (each level the midpoints of the one before), which also
//     splits the segment into two Bézier halves.
//   - the monomial form Q(t) = T·M_B·G_B (bezier_curve.h), whose product the curve evaluates;
//   - the forward-differences table (forward_differences.h): f, Δf, Δ²f, Δ³f step by step, beside
//     direct evaluation at the same t and their difference (rounding only).
// Both use the curve's own code (BezierCurve::evaluate, ForwardDifferences), so the table shows
// exactly what the animation computed.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "curves/bezier_curve.h"

namespace cglab::curves {

// levels[0]: P1 … P4; levels[1]: 3 points; levels[2]: 2 points; levels[3]: Q(t) alone.
using Construction = std::array<ValueSets, 4>;
Construction de_casteljau(const FourRows& geometry, double t);

struct ForwardDifferenceRow {
  int step = 0;  // j: t = j/K
  double t = 0;
  std::vector<double> forward;                // f_j by forward differences
  std::array<std::vector<double>, 3> deltas;  // Δf_j, Δ²f_j, Δ³f_j
  std::vector<double> direct;                 // T·M_B·G_B at t
  double difference = 0;                      // max over the columns of |forward − direct|
};

// Rows first … last (clamped to 0 … steps) of segment `segment` walked in `steps` steps.
std::vector<ForwardDifferenceRow> forward_difference_table(const BezierCurve& curve, std::size_t segment, int steps,
                                                           int first, int last);

}  // namespace cglab::curves
