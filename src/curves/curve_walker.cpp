// See curve_walker.h.
#include "curves/curve_walker.h"

#include <cmath>

namespace cglab::curves {

int steps_for_increment(double increment) {
  if (!(increment > 0)) return 10000000;
  const double k = std::round(1.0 / increment);
  return k < 1 ? 1 : (k > 1e7 ? 10000000 : static_cast<int>(k));
}

CurveWalker::CurveWalker(const BezierCurve& curve, int steps_per_segment, Method method) {
  restart(curve, steps_per_segment, method);
}

void CurveWalker::restart(const BezierCurve& curve, int steps_per_segment, Method method) {
  curve_ = &curve;
  steps_ = steps_per_segment < 1 ? 1 : steps_per_segment;
  method_ = method;
  value_.resize(curve.dimension());
  enter_segment(segment_ < curve.segment_count() ? segment_ : 0);
}

void CurveWalker::enter_segment(std::size_t segment) {
  segment_ = segment;
  step_ = 0;
  if (method_ == Method::Forward) {
    differences_.start(curve_->coefficients(segment_), steps_);
    value_.assign(differences_.value().begin(), differences_.value().end());
  } else {
    curve_->evaluate(segment_, 0.0, value_);
  }
}

void CurveWalker::advance(bool skip_joint) {
  if (step_ >= steps_ || (skip_joint && step_ + 1 >= steps_)) {
    enter_segment((segment_ + 1) % curve_->segment_count());
    return;
  }
  ++step_;
  if (method_ == Method::Forward) {
    differences_.advance();
    value_.assign(differences_.value().begin(), differences_.value().end());
  } else {
    curve_->evaluate(segment_, t(), value_);
  }
}

}  // namespace cglab::curves
