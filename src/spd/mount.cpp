// SPD "mount", after Eric Haines' Standard Procedural Databases (SPD 3.14, mount.c): a fractal
// mountain by Carpenter's midpoint displacement on a square grid over [−1, 1]², 2^size cells a side
// written as 2 · 4^size triangles, with a pyramid of four glass spheres in front; one light.
// The displacements come from SPD's own deterministic generator, reproduced exactly: its "old,
// faulty" hash of the grid point (kept by SPD for comparable tests) seeds Numerical Recipes'
// GASDEV-style Gaussian deviate. Our code; constants, hash and order of output are SPD's.
#include <array>
#include <cmath>

#include "core/error.h"
#include "spd/generators.h"
#include "spd/spd_math.h"

namespace cglab::spd {

namespace {

constexpr double kFractalDimension = 2.2;
constexpr long kMountainNumber = 21;  // SPD's MOUNTAIN_NO: a different number, a different mountain
constexpr double kCorner = -1.0, kWidth = 2.0;

// SPD's hash of a grid point (x, y) for a mountain of size factor `size` (only the low 16 bits
// count, so the width of unsigned long does not matter; size ≤ 7 keeps every shift non-negative).
long grid_hash(int x, int y, int size) {
  const auto ux = static_cast<unsigned long>(x), uy = static_cast<unsigned long>(y);
  return static_cast<long>(((ux << (23 - size)) + (uy << (15 - size)) + (ux << (7 - size))) & 0xffffUL);
}

// A Gaussian deviate (polar Box–Muller) from a linear congruential generator started at `seed`
// (SPD's lib_gauss_rand: m = 134456, a = 8121, c = 28411).
double gauss(long seed) {
  constexpr long m = 134456, a = 8121, c = 28411;
  long x1 = 0, x2 = seed;
  double v1 = 0, v2 = 0, r = 0;
  do {
    x1 = (c + x2 * a) % m;
    x2 = (c + x1 * a) % m;
    v1 = static_cast<double>(x1) * 2.0 * 1.0 / static_cast<double>(m) - 1.0;
    v2 = static_cast<double>(x2) * 2.0 * 1.0 / static_cast<double>(m) - 1.0;
    r = v1 * v1 + v2 * v2;
  } while (r >= 1.0);
  return v1 * std::sqrt(-2.0 * std::log(r) / r);
}

struct Mountain {
  NffWriter& out;
  int size;
  double cells;  // 2^size, as SPD's fnum_pts
  double roughness;

  double displacement(int x, int y) const { return gauss(kMountainNumber + grid_hash(x, y, size)); }

  // The square of `width` cells with lower-left grid point (x, y) and corner heights ll, lr, ur, ul
  // (counter-clockwise from lower left): split in four with displaced midpoints, or written as two
  // triangles once it is one cell.
  void grow(int width, int x, int y, double ll, double lr, double ur, double ul) const {
    if (width == 1) {
      const double left = kCorner + static_cast<double>(x) * kWidth / cells,
                   right = kCorner + static_cast<double>(x + 1) * kWidth / cells;
      const double lower = kCorner + static_cast<double>(y) * kWidth / cells,
                   upper = kCorner + static_cast<double>(y + 1) * kWidth / cells;
      const std::array<Vec3d, 4> corner = {Vec3d{left, lower, ll}, Vec3d{right, lower, lr}, Vec3d{right, upper, ur},
                                           Vec3d{left, upper, ul}};
      out.polygon(std::array<Vec3d, 3>{corner[0], corner[1], corner[2]});
      out.polygon(std::array<Vec3d, 3>{corner[2], corner[3], corner[0]});
      return;
    }
    const int half = width >> 1;
    const double rise = static_cast<double>(half) * kWidth / cells * roughness;
    const double lower = (ll + lr) / 2.0 + rise * displacement(x + half, y);
    const double right = (lr + ur) / 2.0 + rise * displacement(x + width, y + half);
    const double upper = (ur + ul) / 2.0 + rise * displacement(x + half, y + width);
    const double left = (ul + ll) / 2.0 + rise * displacement(x, y + half);
    const double middle = (ll + lr + ur + ul) / 4.0 + 1.4142136 * rise * displacement(x + half, y + half);
    grow(half, x, y, ll, lower, middle, left);
    grow(half, x + half, y, lower, lr, right, middle);
    grow(half, x + half, y + half, middle, right, ur, upper);
    grow(half, x, y + half, left, middle, upper, ul);
  }
};

// Four spheres of radius center.w in a tetrahedral pyramid: one on top, three around below.
void write_glass_spheres(NffWriter& out, const Vec4d& center) {
  const Vec3d top{0.0, 0.0, center.w * std::sqrt(3.0 / 2.0)};
  out.sphere(center.xyz() + top, center.w);
  const Vec3d first =
      spd_transform_vector(spd_axis_rotation(normalize(Vec3d{1.0, 1.0, 0.0}), std::acos(-1.0 / 3.0)), top);
  for (int k = 0; k < 3; ++k)
    out.sphere(spd_transform_vector(rotation_z(k * 2.0 * pi / 3.0), first) + center.xyz(), center.w);
}

}  // namespace

void write_mount(NffWriter& out, int size) {
  if (size < 1 || size > 7)
    throw Error("spd: mount's size factor must be 1 to 7 (SPD's grid hash), got " + std::to_string(size));
  out.background({0.078, 0.361, 0.753});
  out.view({-1.6, 1.6, 1.7}, {0, 0, 0}, {0, 0, 1}, 45, 0.01, 512, 512);
  out.light({-100, -100, 100});
  out.surface({{1, 1, 1}, 0.1, 0.1, phong_exponent(6.7), 0.9, 1.5});
  write_glass_spheres(out, {-0.8, 0.8, 1.0, 0.17});
  out.surface({{0.5, 0.45, 0.35}, 1.0, 0.0, phong_exponent(0), 0.0, 0.0});
  const int cells = 1 << size;
  // Each halving of the cells scales the displacement by this (from the fractal dimension).
  const double ratio = 2.0 / std::exp(std::log(2.0) / (kFractalDimension - 1.0));
  const Mountain mountain{out, size, static_cast<double>(cells), std::sqrt(ratio * ratio - 1.0)};
  mountain.grow(cells, 0, 0, 0.0, 0.0, 0.0, 0.0);
}

}  // namespace cglab::spd
