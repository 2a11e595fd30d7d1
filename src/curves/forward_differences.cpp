// See forward_differences.h.
#include "curves/forward_differences.h"

namespace cglab::curves {

void ForwardDifferences::start(const FourRows& c, int steps) {
  steps_ = steps < 1 ? 1 : steps;
  step_ = 0;
  const double d = 1.0 / steps_, d2 = d * d, d3 = d2 * d;
  const std::size_t dim = c[0].size();
  f_.resize(dim), d1_.resize(dim), d2_.resize(dim), d3_.resize(dim);
  for (std::size_t k = 0; k < dim; ++k) {
    f_[k] = c[3][k];
    d1_[k] = c[0][k] * d3 + c[1][k] * d2 + c[2][k] * d;
    d2_[k] = 6 * c[0][k] * d3 + 2 * c[1][k] * d2;
    d3_[k] = 6 * c[0][k] * d3;
  }
}

void ForwardDifferences::advance() {
  for (std::size_t k = 0; k < f_.size(); ++k) {
    f_[k] += d1_[k];
    d1_[k] += d2_[k];
    d2_[k] += d3_[k];
  }
  ++step_;
}

}  // namespace cglab::curves
