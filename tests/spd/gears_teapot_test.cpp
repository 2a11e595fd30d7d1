// Tests of the SPD gears and teapot generators: statement counts derived from the
// generators' published descriptions (teeth per gear, patches × grid), the geometry they describe
// (tooth radii, gear grid, face orientation, checkerboard), the teapot's vertices and normals
// against a second evaluation of the Bézier patches (Bernstein polynomials, not the generator's
// power basis), and loading through the project's NFF parser. (The byte-for-byte comparison with
// SPD's own files, skipped in a bare clone, is generators_test.cpp's SpdReference, for all seven.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/text_input.h"
#include "raytrace/nff_parser.h"
#include "spd/generators.h"
#include "spd/nff_statements.h"
#include "spd/teapot_patches.h"

using namespace cglab;

namespace {

using cglab::testing::generate_spd;
using cglab::testing::read_statements;
using Statements = cglab::testing::NffStatements;
using Polygon = cglab::testing::NffPolygon;

Vec3d cross_product(const Vec3d& a, const Vec3d& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot_product(const Vec3d& a, const Vec3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length_of(const Vec3d& a) { return std::sqrt(dot_product(a, a)); }

// %g keeps six significant digits: a printed number is within this of the exact one.
double printed_tolerance(double value) { return 1e-5 * std::max(1.0, std::fabs(value)); }

void expect_printed_near(const Vec3d& printed, const Vec3d& exact, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(printed[i], exact[i], printed_tolerance(exact[i])) << what << " [" << i << "]";
}

// The area vector of a planar polygon (Newell's formula): its direction is the side the polygon
// faces by the right-hand rule, its length the area.
Vec3d area_vector(const std::vector<Vec3d>& v) {
  Vec3d sum{0, 0, 0};
  for (std::size_t i = 0; i < v.size(); ++i) sum += cross_product(v[i], v[(i + 1) % v.size()]);
  return sum * 0.5;
}

// ---------------------------------------------------------------- gears

constexpr int teeth = 36;

// SPD: the gear pitch radius R makes n gears, their teeth stopping at 0.995 R and rooted at 0.9 R,
// spaced 1.9 R apart, fill [-1, 1]: R = 1 / (n − (n − 1) · 0.05).
double gear_radius(int n) { return 1.0 / (n - (n - 1) * 0.05); }

TEST(SpdGears, StatementCountsFollowFromToothCount) {
  for (int n = 1; n <= 4; ++n) {
    const Statements s = read_statements(generate_spd("gears", n));
    const int gears = n * n * n;
    // per gear: a top and a bottom face, and one side rectangle per outline edge (4 per tooth)
    EXPECT_EQ(s.count("p"), 1 + gears * (2 + 4 * teeth)) << "size " << n;
    EXPECT_EQ(s.count("f"), 1 + gears) << "size " << n;
    EXPECT_EQ(s.count("l"), 5);
    EXPECT_EQ(s.count("v"), 1);
    EXPECT_EQ(s.count("b"), 1);
    EXPECT_EQ(s.count("pp") + s.count("s") + s.count("c"), 0);
  }
  // SPD's table: 9345 polygons at the default size 4.
  EXPECT_EQ(read_statements(generate_spd("gears", 4)).count("p"), 9345);
}

TEST(SpdGears, GearsAreToothedOutlinesOnTheDescribedGrid) {
  for (const int n : {2, 4}) {
    const Statements s = read_statements(generate_spd("gears", n));
    const double radius = gear_radius(n);
    const double thickness = std::min(0.1, 1.0 / (2.0 * n));
    ASSERT_EQ(s.polygons.size(), std::size_t(1 + n * n * n * (2 + 4 * teeth)));
    std::size_t index = 1;  // after the ground square
    int transmitters = 0;
    for (int iz = 0; iz < n; ++iz) {
      for (int iy = 0; iy < n; ++iy) {
        for (int ix = 0; ix < n; ++ix) {
          const std::string gear = "size " + std::to_string(n) + " gear " + std::to_string(ix) + "," +
                                   std::to_string(iy) + "," + std::to_string(iz);
          const Vec3d center{-1 + radius + ix * 1.9 * radius, -1 + radius + iy * 1.9 * radius, 1.0 - iz / double(n)};
          const Polygon& top = s.polygons[index];
          const Polygon& bottom = s.polygons[index + 1 + 4 * teeth];
          ASSERT_EQ(top.vertices.size(), std::size_t(4 * teeth)) << gear;
          ASSERT_EQ(bottom.vertices.size(), std::size_t(4 * teeth)) << gear;
          // outline: per tooth two points on the tip circle, then two on the root circle
          for (std::size_t k = 0; k < top.vertices.size(); ++k) {
            const Vec3d& v = top.vertices[k];
            const double expected = (k % 4 < 2 ? 0.995 : 0.9) * radius;
            EXPECT_NEAR(std::hypot(v.x - center.x, v.y - center.y), expected, 2e-5) << gear << " vertex " << k;
            EXPECT_NEAR(v.z, center.z, 1e-5) << gear;
            EXPECT_NEAR(bottom.vertices[k].z, center.z - thickness, 1e-5) << gear;
          }
          // the top faces up (+z), the bottom down, by their vertex order
          EXPECT_GT(area_vector(top.vertices).z, 0.0) << gear;
          EXPECT_LT(area_vector(bottom.vertices).z, 0.0) << gear;
          // the sides join consecutive outline points straight down through the gear's thickness
          for (int side = 0; side < 4 * teeth; ++side) {
            const Polygon& r = s.polygons[index + 1 + side];
            ASSERT_EQ(r.vertices.size(), 4u);
            expect_printed_near(r.vertices[0], top.vertices[side], gear + " side");
            expect_printed_near(r.vertices[3], top.vertices[(side + 1) % (4 * teeth)], gear + " side");
            EXPECT_NEAR(r.vertices[0].z - r.vertices[1].z, thickness, 2e-5) << gear;
            // outward: the side's area vector points away from the gear's axis
            const Vec3d mid = (r.vertices[0] + r.vertices[2]) * 0.5 - center;
            EXPECT_GT(area_vector(r.vertices).x * mid.x + area_vector(r.vertices).y * mid.y, 0.0)
                << gear << " side " << side;
          }
          // SPD: every gear whose (4 ix + 2 iy + iz) is a multiple of 5 is glass (T 0.8, ior 1.1)
          const std::vector<double>& f = s.surfaces.at(top.surface);
          const bool glass = (ix * 4 + iy * 2 + iz) % 5 == 0;
          transmitters += glass;
          EXPECT_EQ(f.at(6), glass ? 0.8 : 0.0) << gear;
          EXPECT_EQ(f.at(3), glass ? 0.2 : 1.0) << gear;
          EXPECT_DOUBLE_EQ(std::max({f[0], f[1], f[2]}), 1.0) << gear << ": colour scaled to a maximum of 1";
          index += 2 + 4 * teeth;
        }
      }
    }
    EXPECT_GT(transmitters, 0);
  }
}

// ---------------------------------------------------------------- teapot

// SPD's teapot: 32 patches × s² quadrilaterals × 2 triangles, less the degenerate ones: the four
// lid patches and the four bottom patches have their whole first row at one point, so the s
// first-half triangles of that row (two corners on the point) are dropped: 64 s² − 8 s.
int teapot_triangles(int s) { return 32 * 2 * s * s - 8 * s; }

TEST(SpdTeapot, StatementCountsFollowFromPatchGrid) {
  for (const int s : {1, 2, 3, 5, 12}) {
    const Statements st = read_statements(generate_spd("teapot", s));
    EXPECT_EQ(st.count("pp"), teapot_triangles(s)) << "size " << s;
    EXPECT_EQ(st.count("p"), s * s) << "size " << s << ": one checkerboard square per patch cell";
    EXPECT_EQ(st.count("f"), 3);
    EXPECT_EQ(st.count("l"), 2);
    EXPECT_EQ(st.count("v"), 1);
    EXPECT_EQ(st.count("s") + st.count("c"), 0);
    for (const Polygon& p : st.patches) ASSERT_EQ(p.vertices.size(), 3u);
  }
  // SPD's table: 9120 patches and 144 squares at size factor 12 (9264 primitives).
  EXPECT_EQ(teapot_triangles(12), 9120);
}

struct BernsteinPoint {
  Vec3d position, along_s, along_t;
};

// Direct evaluation Σ B_r(s) B_c(t) P_rc with the cubic Bernstein polynomials and their
// derivatives — independent of the generator's power-basis matrices.
BernsteinPoint bernstein(int patch, double s, double t) {
  auto basis = [](double u) {
    const double v = 1 - u;
    return std::array<double, 4>{v * v * v, 3 * u * v * v, 3 * u * u * v, u * u * u};
  };
  auto derivative = [](double u) {
    const double v = 1 - u;
    return std::array<double, 4>{-3 * v * v, 3 * v * v - 6 * u * v, 6 * u * v - 3 * u * u, 3 * u * u};
  };
  const auto bs = basis(s), bt = basis(t), ds = derivative(s), dt = derivative(t);
  BernsteinPoint r{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const auto& c = spd::teapot::vertices[spd::teapot::patches[patch][row][column]];
      const Vec3d p{c[0], c[1], c[2]};
      r.position += p * (bs[row] * bt[column]);
      r.along_s += p * (ds[row] * bt[column]);
      r.along_t += p * (bs[row] * dt[column]);
    }
  }
  return r;
}

bool at_cusp(const Vec3d& p) { return std::fabs(p.x) <= 1e-4 && std::fabs(p.y) <= 1e-4; }

TEST(SpdTeapot, VerticesAndNormalsMatchDirectBernsteinEvaluation) {
  for (const int size : {3, 12}) {
    const Statements st = read_statements(generate_spd("teapot", size));
    std::size_t emitted = 0;
    for (int patch = 0; patch < 32; ++patch) {
      for (int i = 0; i < size; ++i) {
        for (int j = 0; j < size; ++j) {
          // quad corners (i, j), (i, j+1), (i+1, j+1), (i+1, j); triangles 0-1-2 and 2-3-0
          const std::array<std::array<int, 2>, 4> corners = {{{i, j}, {i, j + 1}, {i + 1, j + 1}, {i + 1, j}}};
          for (int half = 0; half < 2; ++half) {
            std::array<BernsteinPoint, 3> expected;
            int cusps = 0;
            for (int k = 0; k < 3; ++k) {
              const auto& c = corners[(k + 2 * half) % 4];
              expected[k] = bernstein(patch, c[0] / double(size), c[1] / double(size));
              cusps += at_cusp(expected[k].position);
            }
            if (cusps > 1) continue;  // degenerate: not emitted
            ASSERT_LT(emitted, st.patches.size());
            const Polygon& got = st.patches[emitted++];
            for (int k = 0; k < 3; ++k) {
              const std::string what = "size " + std::to_string(size) + " patch " + std::to_string(patch) + " cell " +
                                       std::to_string(i) + "," + std::to_string(j) + " corner " + std::to_string(k);
              expect_printed_near(got.vertices[k], expected[k].position, what + " position");
              Vec3d normal = cross_product(expected[k].along_t, expected[k].along_s);
              if (at_cusp(expected[k].position))
                normal = {0, 0, expected[k].position.z > 1.5 ? 1.0 : -1.0};  // the axis at the lid and base
              else
                normal = normal / length_of(normal);
              expect_printed_near(got.normals[k], normal, what + " normal");
            }
          }
        }
      }
    }
    EXPECT_EQ(emitted, st.patches.size()) << "size " << size;
  }
}

TEST(SpdTeapot, NormalsAreUnitAndFaceTheWayTheTrianglesWind) {
  const Statements st = read_statements(generate_spd("teapot", 12));
  ASSERT_EQ(st.patches.size(), 9120u);
  int against_winding = 0;
  for (const Polygon& p : st.patches) {
    const Vec3d face = cross_product(p.vertices[1] - p.vertices[0], p.vertices[2] - p.vertices[0]);
    for (const Vec3d& n : p.normals) {
      EXPECT_NEAR(length_of(n), 1.0, 1e-5);
      if (dot_product(n, face) <= 0) ++against_winding;
    }
  }
  EXPECT_EQ(against_winding, 0) << "vertex normals on the other side of their triangle";
}

TEST(SpdTeapot, CheckerboardAlternatesOverTheSquare) {
  const int size = 4;
  const Statements st = read_statements(generate_spd("teapot", size));
  ASSERT_EQ(st.polygons.size(), std::size_t(size * size));
  double area = 0;
  for (const Polygon& p : st.polygons) {
    const Vec3d a = area_vector(p.vertices);
    EXPECT_NEAR(a.z, 4.0, 1e-4) << "each square is 2 × 2 and faces up";
    area += a.z;
    const Vec3d center = (p.vertices[0] + p.vertices[2]) * 0.5;
    const int cell_x = static_cast<int>(std::floor((center.x + 4) / 2)),
              cell_y = static_cast<int>(std::floor((center.y + 4) / 2));
    const double grey = st.surfaces.at(p.surface).at(0);
    EXPECT_EQ(grey, (cell_x + cell_y) % 2 ? 1.0 : 0.5) << "white where the cell's index sum is odd";
  }
  EXPECT_NEAR(area, 64.0, 1e-3);
}

TEST(SpdGenerators, RefuseSizesBelowOne) {
  EXPECT_THROW(generate_spd("gears", 0), Error);
  EXPECT_THROW(generate_spd("teapot", -3), Error);
}

// ---------------------------------------------------------------- loading and SPD's own files

TEST(SpdGenerators, GearsAndTeapotLoadInTheNffParser) {
  auto gears_input = TextInput::from_string("gears.nff", generate_spd("gears", 4));
  const raytrace::Scene gears = raytrace::parse_nff(gears_input);
  EXPECT_EQ(gears.lights.size(), 5u);
  EXPECT_EQ(gears.object_count, 9345u);
  // ear clipping: an N-gon gives N − 2 triangles — the ground's 2, per gear 2 × 142 + 144 × 2
  EXPECT_EQ(gears.triangles.size(), 2u + 64u * (2u * 142u + 144u * 2u));
  EXPECT_TRUE(gears.warnings.empty()) << gears.warnings.front();

  auto teapot_input = TextInput::from_string("teapot.nff", generate_spd("teapot", 12));
  const raytrace::Scene teapot = raytrace::parse_nff(teapot_input);
  EXPECT_EQ(teapot.lights.size(), 2u);
  EXPECT_EQ(teapot.object_count, 9264u);
  EXPECT_EQ(teapot.triangles.size(), 9120u + 2u * 144u);
  EXPECT_TRUE(teapot.warnings.empty()) << teapot.warnings.front();
}

}  // namespace
