// See drift.h.
#include "rotations/drift.h"

#include <algorithm>
#include <cmath>

namespace cglab::rotations {

double orthonormality_error(const Mat3d& r) {
  const Mat3d g = transpose(r) * r;
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(g(i, j) - (i == j ? 1.0 : 0.0)));
  return worst;
}

double unit_error(const Quatd& q) { return std::abs(norm(q) - 1.0); }

Mat4d orthonormalized(const Mat4d& m) {
  const Mat3d r = m.linear();
  const Vec3d x = normalize(r.column(0));
  const Vec3d y = normalize(r.column(1) - x * dot(x, r.column(1)));
  const Vec3d z = cross(x, y);
  Mat4d out = m;
  for (int row = 0; row < 3; ++row) {
    out(row, 0) = x[static_cast<std::size_t>(row)];
    out(row, 1) = y[static_cast<std::size_t>(row)];
    out(row, 2) = z[static_cast<std::size_t>(row)];
  }
  return out;
}

}  // namespace cglab::rotations
