// SPD "rings", after Eric Haines' Standard Procedural Databases (SPD 3.14, rings.c): objects of 6
// pentagonal rings (30 spheres joined by 30 cylinders) through the edge midpoints of a
// dodecahedron, stacked in a pyramid seen from its tip: layer d (1 … size) is a d × d grid, so
// size·(size+1)·(2·size+1)/6 objects, 5·size·(size+1)·(2·size+1) spheres and as many cylinders, and
// a white wall behind spanning the 45° view. Three lights.
// Our code; the constants and order of output are SPD's, so the file equals SPD's.
#include <array>
#include <cmath>

#include "spd/generators.h"
#include "spd/spd_math.h"

namespace cglab::spd {

namespace {

constexpr double kRadius = 0.07412;  // of the spheres and cylinders (SPD: "no derivation given")

// The 30 ring points: a pentagon in the xy plane, then five copies tilted by the dodecahedron's
// dihedral angle and turned about z; scaled so that an object with its tubes fits a unit sphere.
std::array<Vec3d, 30> ring_points() {
  std::array<Vec3d, 30> p;
  const double scale = 1.0 / (1.0 + kRadius);
  for (int k = 0; k < 5; ++k)
    p[static_cast<std::size_t>(k)] = {scale * std::cos(k * 2.0 * pi / 5.0), scale * std::sin(k * 2.0 * pi / 5.0), 0.0};
  const Mat4d tilt = rotation_x(2.0 * std::acos(std::cos(pi / 3.0) / std::sin(pi / 5.0)));
  for (int pentagon = 1; pentagon < 6; ++pentagon) {
    const Mat4d turn = rotation_z(pi * (2.0 * (pentagon - 1) + 1.0) / 5.0);
    for (int k = 0; k < 5; ++k)
      p[static_cast<std::size_t>(5 * pentagon + k)] =
          transform_point(turn, transform_point(tilt, p[static_cast<std::size_t>(k)]));
  }
  return p;
}

}  // namespace

void write_rings(NffWriter& out, int size) {
  // Layers 1 apart in x and z, 1/sin(22.5°) apart in y, so each layer just fills the 45° view.
  const double spread = 1.0 / std::sin(pi / 8.0);
  const double y_step = spread, xz_step = 1.0;
  const Vec3d from{-1.0, -spread, 0.5};
  out.background({0.078, 0.361, 0.753});
  out.view(from, {from.x, from.y + 1.0, from.z}, {0, 0, 1}, 45, 1, 512, 512);
  out.light({3.0, -spread, 3.0});
  out.light({-4.0, -spread, 1.0});
  out.light({2.0, -spread, -4.0});

  out.surface({{1, 1, 1}, 1.0, 0.0, phong_exponent(0), 0.0, 0.0});
  const double wall_y = y_step * (size + 1);
  const double wall_half = 1.01 * (wall_y - from.y) * std::tan(pi / 8.0);  // the 45° view + 1 %
  const std::array<Vec3d, 4> wall = {
      Vec3d{wall_half + from.x, wall_y, wall_half + from.z}, Vec3d{-wall_half + from.x, wall_y, wall_half + from.z},
      Vec3d{-wall_half + from.x, wall_y, -wall_half + from.z}, Vec3d{wall_half + from.x, wall_y, -wall_half + from.z}};
  out.polygon(wall);

  // Red, green, blue and their complements, one per ring.
  const std::array<Vec3d, 6> ring_colors = {Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1},
                                            Vec3d{0, 1, 1}, Vec3d{1, 0, 1}, Vec3d{1, 1, 0}};
  const double shine = phong_exponent(37);
  const std::array<Vec3d, 30> points = ring_points();
  for (int layer = 0; layer < size; ++layer) {
    for (int row = 0; row <= layer; ++row) {
      for (int column = 0; column <= layer; ++column) {
        const Vec3d offset{xz_step * (2 * column - layer), y_step * (layer + 1), xz_step * (2 * row - layer)};
        for (std::size_t k = 0; k < 30; ++k) {
          // Each ring closes on itself: its first point joins its last.
          const std::size_t previous = k % 5 == 0 ? k + 4 : k - 1;
          if (k % 5 == 0) out.surface({ring_colors[k / 5], 0.5, 0.2, shine, 0.0, 0.0});
          const Vec3d base = points[k] + offset, apex = points[previous] + offset;
          out.cone(base, kRadius, apex, kRadius);
          out.sphere(base, kRadius);
        }
      }
    }
  }
}

}  // namespace cglab::spd
