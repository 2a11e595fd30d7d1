// Solver of the written homework (see homework.h): every number from core/math at run time.
#include "homework/homework.h"

#include <string>

#include "core/error.h"

namespace cglab::homework {

Points homework_triangle() { return {Vec3d(8, 3, 3), Vec3d(20, 3, -3), Vec3d(8, 12, 3)}; }

namespace {

Points transformed(const Mat4d& m, const Points& p) {
  return {transform_point(m, p[0]), transform_point(m, p[1]), transform_point(m, p[2])};
}

}  // namespace

Solution solve(const Points& p) {
  Solution s;
  s.p = p;

  s.vA = p[1] - p[0];
  s.vB = p[2] - p[0];
  s.len2_vA = length_squared(s.vA);
  s.len2_vB = length_squared(s.vB);
  s.len_vA = length(s.vA);
  s.len_vB = length(s.vB);

  s.vA_cross_vB = cross(s.vA, s.vB);
  if (!(length(s.vA_cross_vB) > 0)) throw Error("homework: the triangle is degenerate (vA and vB are parallel)");
  if (dot(s.vA_cross_vB, toward_reader) == 0)
    throw Error("homework: the triangle is seen edge-on; no normal points toward the reader");
  s.n_is_vA_cross_vB = dot(s.vA_cross_vB, toward_reader) > 0;
  s.n = s.n_is_vA_cross_vB ? s.vA_cross_vB : cross(s.vB, s.vA);

  s.dot_n_vA = dot(s.n, s.vA);
  s.dot_n_vB = dot(s.n, s.vB);

  s.len2_n = length_squared(s.n);
  s.len_n = length(s.n);
  s.n_unit = normalize(s.n);
  s.vA_unit = normalize(s.vA);
  s.vB_unit = normalize(s.vB);

  s.T = translation(-p[1]);
  s.translated = transformed(s.T, p);

  const Vec3d edge = s.translated[0] - s.translated[1];  // P0' − P1' = P0', since P1' is the origin
  if (edge.y != 0)
    throw Error("homework: P0 and P1 differ in y, so no rotation about y lays the bottom edge on the z axis");
  s.angle = std::atan2(-edge.x, edge.z);
  s.edge_tangent = edge.z != 0 ? -edge.x / edge.z : 0;
  s.alternative_angle = s.angle > 0 ? s.angle - pi : s.angle + pi;
  s.R = rotation_y(s.angle);
  const Mat3d r = s.R.linear();
  s.xyz_fixed = xyz_fixed_from_matrix(r);
  s.axis_angle = axis_angle_from_matrix(r);
  s.expmap = expmap_from_matrix(r);
  s.quaternion = to_quaternion(r);

  s.rotated = transformed(s.R * s.T, p);
  s.rotate_then_translate = transformed(s.T * s.R, p);
  return s;
}

}  // namespace cglab::homework
