// SPD "balls" (the sphereflake), after Eric Haines' Standard Procedural Databases (SPD 3.14,
// balls.c): a mirrored sphere of radius 0.5 at the origin sprouts 9 spheres of a third its radius
// touching it (6 around its equator tilted down, 3 on top), each of which does the same, `size`
// levels deep: (9^(size+1) − 1) / 8 spheres, on a square beige floor, three lights.
// Our code; the constants, directions and order of output are SPD's, so the file equals SPD's.
#include <array>
#include <cmath>

#include "spd/generators.h"
#include "spd/spd_math.h"

namespace cglab::spd {

namespace {

// The 9 unit directions of the children of a sphere pointing along +z: three around the
// diagonal (1, 1, −√2)/2 tilted towards the pole, repeated at 120° about z.
using ChildDirections = std::array<Vec4d, 9>;

ChildDirections child_directions() {
  const double d = 1.0 / std::sqrt(2.0);
  std::array<Vec4d, 3> trio = {Vec4d{d, d, 0.0, 0.0}, Vec4d{d, 0.0, -d, 0.0}, Vec4d{0.0, d, -d, 0.0}};
  const Mat4d tilt = spd_axis_rotation(normalize(Vec3d{1.0, -1.0, 0.0}), std::asin(2.0 / std::sqrt(6.0)));
  for (Vec4d& v : trio) v = tilt * v;
  ChildDirections out;
  for (int set = 0; set < 3; ++set) {
    const Mat4d turn = rotation_z(set * 2.0 * pi / 3.0);
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(set * 3 + k)] = turn * trio[static_cast<std::size_t>(k)];
  }
  return out;
}

// center.w is the radius, direction.w the child-to-parent radius ratio (1/3).
void write_flake(NffWriter& out, const ChildDirections& children, int depth, const Vec4d& center,
                 const Vec4d& direction) {
  out.sphere(center.xyz(), center.w);
  if (depth == 0) return;
  // The rotation taking +z to this sphere's direction (children are laid out about +z).
  Mat4d to_direction = Mat4d::identity();
  if (direction.z <= -0.9999) {
    to_direction = rotation_y(pi);
  } else if (direction.z < 0.9999) {
    const Vec3d z_axis{0.0, 0.0, 1.0};
    to_direction =
        spd_axis_rotation(normalize(cross(z_axis, direction.xyz())), std::acos(dot(z_axis, direction.xyz())));
  }
  const double offset = center.w * (1.0 + direction.w);  // parent radius + child radius
  for (const Vec4d& child_direction : children) {
    const Vec4d turned = to_direction * child_direction;
    const Vec4d child{turned.x * offset + center.x, turned.y * offset + center.y, turned.z * offset + center.z,
                      center.w * direction.w};
    const Vec4d next{(child.x - center.x) / offset, (child.y - center.y) / offset, (child.z - center.z) / offset,
                     direction.w};
    write_flake(out, children, depth - 1, child, next);
  }
}

}  // namespace

void write_balls(NffWriter& out, int size) {
  out.background({0.078, 0.361, 0.753});
  out.view({2.1, 1.3, 1.7}, {0, 0, 0}, {0, 0, 1}, 45, 0.01, 512, 512);
  out.light({4, 3, 2});
  out.light({1, -4, 4});
  out.light({-3, 1, 5});
  out.surface({{1.0, 0.75, 0.33}, 0.8, 0.0, phong_exponent(0), 0.0, 1.0});
  const std::array<Vec3d, 4> floor = {Vec3d{12, 12, -0.5}, Vec3d{-12, 12, -0.5}, Vec3d{-12, -12, -0.5},
                                      Vec3d{12, -12, -0.5}};
  out.polygon(floor);
  out.surface({{1.0, 0.9, 0.7}, 0.5, 0.5, phong_exponent(37), 0.0, 1.0});
  write_flake(out, child_directions(), size, {0, 0, 0, 0.5}, {0, 0, 1, 1.0 / 3.0});
}

}  // namespace cglab::spd
