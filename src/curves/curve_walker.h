// Moving along a closed BezierCurve one step at a time, looping forever (Assignment 5 Part II,
// "Animate by moving an object along this sequence of curve segments, looping around
// continuously, and give the user control over the t-increment"). Each segment takes K =
// round(1/increment) equal steps t = j/K, so forward differences (which can only land on multiples
// of δ) and direct evaluation visit exactly the same t values and can be compared value by value.
#pragma once

#include <span>
#include <vector>

#include "curves/bezier_curve.h"
#include "curves/forward_differences.h"

namespace cglab::curves {

enum class Method { Direct, Forward };

// Steps per segment for a t-increment (at least 1, at most 10^7).
int steps_for_increment(double increment);

class CurveWalker {
 public:
  // `curve` must outlive the walker (or be re-given with restart()).
  CurveWalker(const BezierCurve& curve, int steps_per_segment, Method method);
  void restart(const BezierCurve& curve, int steps_per_segment, Method method);

  std::size_t segment() const { return segment_; }
  int step() const { return step_; }
  int steps_per_segment() const { return steps_; }
  double t() const { return static_cast<double>(step_) / steps_; }
  Method method() const { return method_; }
  // The curve value at (segment, t) by the walker's method.
  std::span<const double> value() const { return value_; }

  // Next sample: t += 1/K; past the end of a segment (or with `skip_joint` at t = 1, whose value is
  // the next segment's t = 0) it restarts at t = 0 of the next segment, wrapping after the last.
  void advance(bool skip_joint = true);

 private:
  void enter_segment(std::size_t segment);
  const BezierCurve* curve_ = nullptr;
  std::size_t segment_ = 0;
  int step_ = 0, steps_ = 1;
  Method method_ = Method::Forward;
  ForwardDifferences differences_;
  std::vector<double> value_;
};

}  // namespace cglab::curves
