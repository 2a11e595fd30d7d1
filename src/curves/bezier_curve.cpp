// See bezier_curve.h.
#include "curves/bezier_curve.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace cglab::curves {

BezierCurve::BezierCurve(ValueSets points) : points_(std::move(points)) {
  if (points_.size() < 3)
    throw Error("a Bezier curve needs at least 3 sets of values, found " + std::to_string(points_.size()));
  const std::size_t dim = points_.front().size();
  if (dim == 0) throw Error("a Bezier curve needs at least one value per set");
  for (const auto& p : points_) {
    if (p.size() != dim) throw Error("every set of a Bezier curve needs the same number of values");
    for (double v : p)
      if (!(std::abs(v) <= kMaxCurveValue))
        throw Error("a Bezier curve's values must be finite and at most 1e300 in magnitude");
  }

  const std::size_t n = points_.size();
  geometry_.resize(n);
  coefficients_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> m0 = midpoint(i), m1 = midpoint((i + 1) % n);
    const std::vector<double>& p = points_[(i + 1) % n];
    FourRows& g = geometry_[i];
    for (auto& row : g) row.resize(dim);
    for (std::size_t k = 0; k < dim; ++k) {
      g[0][k] = m0[k];
      g[1][k] = m0[k] / 3 + 2 * p[k] / 3;
      g[2][k] = m1[k] / 3 + 2 * p[k] / 3;
      g[3][k] = m1[k];
    }
    FourRows& c = coefficients_[i];
    for (std::size_t r = 0; r < 4; ++r) {
      c[r].assign(dim, 0.0);
      for (std::size_t j = 0; j < 4; ++j)
        for (std::size_t k = 0; k < dim; ++k) c[r][k] += kBezierBasis[r][j] * g[j][k];
    }
  }
}

std::vector<double> BezierCurve::midpoint(std::size_t i) const {
  const auto& a = points_[i];
  const auto& b = points_[(i + 1) % points_.size()];
  std::vector<double> m(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) m[k] = (a[k] + b[k]) / 2;
  return m;
}

void BezierCurve::evaluate(std::size_t segment, double t, std::span<double> out) const {
  const FourRows& c = coefficients_[segment];
  const double T[4] = {t * t * t, t * t, t, 1.0};
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = T[0] * c[0][k] + T[1] * c[1][k] + T[2] * c[2][k] + T[3] * c[3][k];
}

std::vector<double> BezierCurve::evaluate(std::size_t segment, double t) const {
  std::vector<double> out(dimension());
  evaluate(segment, t, out);
  return out;
}

std::vector<double> BezierCurve::derivative(std::size_t segment, double t) const {
  const FourRows& c = coefficients_[segment];
  std::vector<double> out(dimension());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = 3 * t * t * c[0][k] + 2 * t * c[1][k] + c[2][k];
  return out;
}

}  // namespace cglab::curves
