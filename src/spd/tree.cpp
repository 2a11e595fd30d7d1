// SPD "tree", after Eric Haines' Standard Procedural Databases (SPD 3.14, tree.c): a tree grown by
// Aono & Kunii's method (IEEE CG&A, May 1984). Every branch is a cone capped by a sphere and
// carries two smaller branches (turned 40° and 25° off its axis, 140° apart around it, shortened
// to 0.65 and 0.70), `size` levels deep: 2^(size+1) − 1 cones and as many spheres, on a square green
// field, seven lights.
// Our code; the constants and order of output are SPD's, so the file equals SPD's.
#include <array>

#include "spd/generators.h"
#include "spd/spd_math.h"

namespace cglab::spd {

namespace {

constexpr double kBranchDiameter = 0.67;    // a child's width (and scale) relative to its parent
constexpr double kWidthHeightRatio = 0.15;  // a branch's base radius relative to its length

// A branch's frame relative to its parent's: turn about x by the branching angle, then about z by
// the divergence, then shrink and move to the parent's tip (z = 1).
Mat4d branch_frame(double branch_angle_degrees, double divergence_degrees, double contraction) {
  const Mat4d turned = rotation_z(divergence_degrees * pi / 180.0) * rotation_x(branch_angle_degrees * pi / 180.0);
  Mat4d shrink_and_move = Mat4d::identity();
  shrink_and_move(0, 0) = shrink_and_move(1, 1) = shrink_and_move(2, 2) = contraction;
  shrink_and_move(2, 3) = 1.0;
  return shrink_and_move * turned;
}

void grow(NffWriter& out, const std::array<Mat4d, 2>& branches, const Mat4d& frame, double scale, int depth) {
  const double base_radius = scale * kWidthHeightRatio;
  const Vec3d base = transform_point(frame, Vec3d{0.0, 0.0, 0.0}), apex = transform_point(frame, Vec3d{0.0, 0.0, 1.0});
  const double apex_radius = base_radius * kBranchDiameter;
  out.cone(base, base_radius, apex, apex_radius);
  out.sphere(apex, apex_radius);
  if (depth == 0) return;
  for (const Mat4d& branch : branches) grow(out, branches, frame * branch, scale * kBranchDiameter, depth - 1);
}

}  // namespace

void write_tree(NffWriter& out, int size) {
  out.background({0.078, 0.361, 0.753});
  out.view({4.5, 0.4, 2.0}, {0.0, 0.0, 1.5}, {0, 0, 1}, 45, 1, 512, 512);
  for (const Vec3d& light : {Vec3d{-5, 5, 50}, Vec3d{30, -30, 30}, Vec3d{-40, -30, 20}, Vec3d{10, 30, 40},
                             Vec3d{-30, 40, 10}, Vec3d{50, 25, 20}, Vec3d{-10, -60, 30}})
    out.light(light);
  out.surface({{0.2, 0.7, 0.2}, 1.0, 0.0, phong_exponent(0), 0.0, 0.0});
  const std::array<Vec3d, 4> field = {Vec3d{50, 50, 0}, Vec3d{-50, 50, 0}, Vec3d{-50, -50, 0}, Vec3d{50, -50, 0}};
  out.polygon(field);
  out.surface({{0.55, 0.4, 0.2}, 1.0, 0.0, phong_exponent(0), 0.0, 0.0});
  const std::array<Mat4d, 2> branches = {branch_frame(40.0, 90.0, 0.65), branch_frame(25.0, 140.0 + 90.0, 0.70)};
  grow(out, branches, Mat4d::identity(), 1.0, size);
}

}  // namespace cglab::spd
