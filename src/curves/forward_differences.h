// Forward differences (textbook section 11.2.9; Assignment 5 Part II, 515 level): stepping a cubic
// f(t) = a t³ + b t² + c t + d from t = 0 to 1 in K equal steps δ = 1/K with three additions per
// value instead of evaluating the polynomial. Start values, from the monomial coefficients:
//   f0 = d,  Δf0 = aδ³ + bδ² + cδ,  Δ²f0 = 6aδ³ + 2bδ²,  Δ³f = 6aδ³;
// each step: f += Δf; Δf += Δ²f; Δ²f += Δ³f. Restarted at every segment (docs/reference.md).
#pragma once

#include <span>
#include <vector>

#include "curves/bezier_curve.h"

namespace cglab::curves {

class ForwardDifferences {
 public:
  // Starts at t = 0 of a segment whose monomial coefficients are `coefficients` (rows t³ t² t 1),
  // for `steps` >= 1 steps up to t = 1.
  void start(const FourRows& coefficients, int steps);
  // The value at the current step j (t = j/K).
  std::span<const double> value() const { return f_; }
  // Δf, Δ²f and Δ³f at the current step (order 1, 2, 3): the table's other columns.
  std::span<const double> difference(int order) const { return order == 1 ? d1_ : order == 2 ? d2_ : d3_; }
  int step() const { return step_; }
  int steps() const { return steps_; }
  // Moves to step j + 1; once step() == steps() the segment is done.
  void advance();

 private:
  std::vector<double> f_, d1_, d2_, d3_;
  int step_ = 0, steps_ = 1;
};

}  // namespace cglab::curves
