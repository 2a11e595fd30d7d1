// The closed piecewise-cubic Bézier curve of Assignment 5 Part II, built exactly as the spec (and
// docs/reference.md, "Curves") constructs it from n >= 3 sets of values p_i of any dimension:
//   m_i = (p_i + p_(i+1)%n) / 2, and segment i (from m_i to m_(i+1)%n) has the geometry rows
//   P1 = m_i, P2 = m_i/3 + 2p_(i+1)%n/3, P3 = m_(i+1)%n/3 + 2p_(i+1)%n/3, P4 = m_(i+1)%n,
// evaluated in the monomial form Q(t) = T·M_B·G_B with T = [t³ t² t 1]. The curve passes through
// every midpoint and is C¹ there, because P3 of one segment, the joint m, and P2 of the next are
// collinear with equal spacing (both tangents equal p_(i+1)%n … m differences times 2).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "curves/curve_file.h"

namespace cglab::curves {

// The Bézier basis matrix M_B (textbook notation), rows multiplying T = [t³ t² t 1].
inline constexpr std::array<std::array<double, 4>, 4> kBezierBasis = {{
    {{-1, 3, -3, 1}},
    {{3, -6, 3, 0}},
    {{-3, 3, 0, 0}},
    {{1, 0, 0, 0}},
}};

// A 4 × dimension matrix stored as its four rows (G_B, or the monomial coefficients M_B·G_B).
using FourRows = std::array<std::vector<double>, 4>;

class BezierCurve {
 public:
  // Throws cglab::Error if there are fewer than 3 sets or they differ in dimension.
  explicit BezierCurve(ValueSets points);

  std::size_t segment_count() const { return points_.size(); }
  std::size_t dimension() const { return points_.front().size(); }
  const ValueSets& points() const { return points_; }

  // m_i, the point segment i starts at (and segment i-1 ends at).
  std::vector<double> midpoint(std::size_t i) const;
  // G_B of segment i: rows P1 … P4.
  FourRows geometry(std::size_t segment) const { return geometry_[segment]; }
  // M_B·G_B of segment i: rows are the coefficients of t³, t², t, 1.
  const FourRows& coefficients(std::size_t segment) const { return coefficients_[segment]; }

  // Direct evaluation Q(t) = T·(M_B·G_B) of one segment at t in [0, 1], into `out` (dimension()).
  void evaluate(std::size_t segment, double t, std::span<double> out) const;
  std::vector<double> evaluate(std::size_t segment, double t) const;
  // dQ/dt = [3t² 2t 1 0]·M_B·G_B (for the C¹ test and for drawing tangents).
  std::vector<double> derivative(std::size_t segment, double t) const;

 private:
  ValueSets points_;
  std::vector<FourRows> geometry_;
  std::vector<FourRows> coefficients_;
};

}  // namespace cglab::curves
