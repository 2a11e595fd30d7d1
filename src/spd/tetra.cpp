// SPD "tetra", after Eric Haines' Standard Procedural Databases (SPD 3.14, tetra.c): the
// tetrahedral pyramid of Glassner (1984) and Kay & Kajiya (1986). A tetrahedron (four alternate
// corners of a cube) is replaced by four half-size ones at its corners, size − 1 times, and the
// smallest are written as triangles: 4^size triangles, one light, Kay's view.
// Our code; constants, view and order of output are SPD's, so the file equals SPD's.
#include <array>

#include "spd/generators.h"

namespace cglab::spd {

namespace {

// The corners (±1, ±1, ±1) with x·y·z = 1, in SPD's order (x, then y, then z ascending).
constexpr std::array<std::array<int, 3>, 4> kCorners = {{{-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}, {1, 1, 1}}};

// center: the cube's center; half: its half side.
void write_tetra(NffWriter& out, int depth, const Vec3d& center, double half) {
  if (depth <= 1) {
    std::array<Vec3d, 4> corner;
    for (std::size_t k = 0; k < 4; ++k)
      corner[k] = {center.x + kCorners[k][0] * half, center.y + kCorners[k][1] * half,
                   center.z + kCorners[k][2] * half};
    // Face f uses corners f, f+1, f+2 (mod 4), reversed for odd f so every face winds outward.
    for (std::size_t face = 0; face < 4; ++face) {
      std::array<Vec3d, 3> triangle;
      for (std::size_t v = 0; v < 3; ++v) triangle[v] = corner[(face + v) % 4];
      if (face % 2 == 1) std::swap(triangle[0], triangle[2]);
      out.polygon(triangle);
    }
    return;
  }
  for (const auto& c : kCorners)
    write_tetra(out, depth - 1,
                {center.x + c[0] * half / 2.0, center.y + c[1] * half / 2.0, center.z + c[2] * half / 2.0}, half / 2.0);
}

}  // namespace

void write_tetra(NffWriter& out, int size) {
  out.background({0.078, 0.361, 0.753});
  out.view({1.022846, -3.177154, -2.174512}, {-0.004103, -0.004103, 0.216539}, {-0.816497, -0.816497, 0.816497}, 45, 1,
           512, 512);
  out.light({2, -18, -5});
  out.surface({{1.0, 0.2, 0.2}, 1.0, 0.0, phong_exponent(0), 0.0, 0.0});
  write_tetra(out, size, {0, 0, 0}, 1.0);
}

}  // namespace cglab::spd
