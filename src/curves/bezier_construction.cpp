// See bezier_construction.h.
#include "curves/bezier_construction.h"

#include <algorithm>
#include <cmath>

#include "curves/forward_differences.h"

namespace cglab::curves {

Construction de_casteljau(const FourRows& geometry, double t) {
  Construction c;
  c[0].assign(geometry.begin(), geometry.end());
  for (std::size_t level = 1; level < 4; ++level) {
    const ValueSets& above = c[level - 1];
    for (std::size_t i = 0; i + 1 < above.size(); ++i) {
      std::vector<double> point(above[i].size());
      for (std::size_t k = 0; k < point.size(); ++k) point[k] = (1 - t) * above[i][k] + t * above[i + 1][k];
      c[level].push_back(std::move(point));
    }
  }
  return c;
}

std::vector<ForwardDifferenceRow> forward_difference_table(const BezierCurve& curve, std::size_t segment, int steps,
                                                           int first, int last) {
  std::vector<ForwardDifferenceRow> rows;
  ForwardDifferences walk;
  walk.start(curve.coefficients(segment), steps);
  first = std::clamp(first, 0, walk.steps()), last = std::clamp(last, 0, walk.steps());
  for (int j = 0; j <= last; ++j, walk.advance()) {
    if (j < first) continue;
    ForwardDifferenceRow row;
    row.step = j;
    row.t = static_cast<double>(j) / walk.steps();
    row.forward.assign(walk.value().begin(), walk.value().end());
    for (int order = 1; order <= 3; ++order)
      row.deltas[static_cast<std::size_t>(order - 1)].assign(walk.difference(order).begin(),
                                                             walk.difference(order).end());
    row.direct = curve.evaluate(segment, row.t);
    for (std::size_t k = 0; k < row.direct.size(); ++k)
      row.difference = std::max(row.difference, std::abs(row.forward[k] - row.direct[k]));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace cglab::curves
