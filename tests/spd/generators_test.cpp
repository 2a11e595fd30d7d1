// The SPD generators: statement counts and view from SPD's published formulas
// and constants (not from running the code), geometric properties each scene's description
// implies, loading by the project's NFF parser, and — where SPD's own files are present (spd_reference.h) —
// byte-for-byte equality with SPD's own generated files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "core/text_input.h"
#include "raytrace/nff_parser.h"
#include "spd/generators.h"
#include "spd/nff_statements.h"
#include "support/run_command.h"
#include "support/spd_reference.h"

using namespace cglab;
using cglab::testing::generate_spd;
using cglab::testing::NffStatements;
using cglab::testing::read_statements;

namespace {

long long power(long long base, int exponent) {
  long long r = 1;
  for (int k = 0; k < exponent; ++k) r *= base;
  return r;
}

struct Counts {
  long long l, f, s, p, pp, c;
};

void expect_counts(const NffStatements& st, const Counts& want, const std::string& what) {
  EXPECT_EQ(st.count("l"), want.l) << what;
  EXPECT_EQ(st.count("f"), want.f) << what;
  EXPECT_EQ(st.count("s"), want.s) << what;
  EXPECT_EQ(st.count("p"), want.p) << what;
  EXPECT_EQ(st.count("pp"), want.pp) << what;
  EXPECT_EQ(st.count("c"), want.c) << what;
  EXPECT_EQ(st.count("v"), 1) << what;
  EXPECT_EQ(st.count("b"), 1) << what;
}

std::string view_block(const char* from, const char* at, const char* up, const char* hither) {
  return std::string("v\nfrom ") + from + "\nat " + at + "\nup " + up + "\nangle 45\nhither " + hither +
         "\nresolution 512 512\n";
}

std::string g(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

double triangle_area(const std::vector<Vec3d>& t) { return 0.5 * length(cross(t[1] - t[0], t[2] - t[0])); }

}  // namespace

TEST(SpdGenerators, ListHasTheSevenWithSpdDefaultSizes) {
  // SPD's defaults (the sizes of its distributed files and of SPD-Readme.txt's table).
  const std::map<std::string, int> defaults = {{"balls", 4},   {"gears", 4}, {"mount", 6}, {"rings", 7},
                                               {"teapot", 12}, {"tetra", 6}, {"tree", 11}};
  ASSERT_EQ(spd::generators().size(), defaults.size());
  for (const auto& [name, size] : defaults) {
    const spd::Generator* gen = spd::find_generator(name);
    ASSERT_NE(gen, nullptr) << name;
    EXPECT_EQ(gen->default_size, size) << name;
    EXPECT_LE(gen->min_size, size) << name;
    EXPECT_GE(gen->max_size, size) << name;
    EXPECT_EQ(gen->min_size, 1) << name;
  }
  EXPECT_EQ(spd::find_generator("sphereflake"), nullptr);
}

TEST(SpdGenerators, BallsCountsFollowTheGeometricSeries) {
  for (int n = 1; n <= 4; ++n) {
    const NffStatements st = read_statements(generate_spd("balls", n));
    expect_counts(st, {3, 2, (power(9, n + 1) - 1) / 8, 1, 0, 0}, "balls size " + std::to_string(n));
  }
  EXPECT_EQ(read_statements(generate_spd("balls", 4)).view, view_block("2.1 1.3 1.7", "0 0 0", "0 0 1", "0.01"));
}

TEST(SpdGenerators, BallsChildrenTouchAParentThreeTimesTheirSize) {
  const NffStatements st = read_statements(generate_spd("balls", 2));
  // Level k has 9^k spheres of radius 0.5 / 3^k, each touching (center distance r + 3r) one of
  // level k − 1; %g keeps six digits, hence the tolerance.
  std::map<int, int> per_level;
  for (const auto& s : st.spheres) {
    const int level = static_cast<int>(std::lround(std::log(0.5 / s.radius) / std::log(3.0)));
    EXPECT_NEAR(s.radius, 0.5 / std::pow(3.0, level), 1e-6);
    ++per_level[level];
    if (level == 0) {
      EXPECT_EQ(length(s.center), 0.0);
      continue;
    }
    int parents = 0;
    for (const auto& p : st.spheres)
      if (std::abs(p.radius - 3 * s.radius) < 1e-5 && std::abs(distance(p.center, s.center) - 4 * s.radius) < 1e-5)
        ++parents;
    EXPECT_EQ(parents, 1) << "sphere at " << s.center.x << " " << s.center.y << " " << s.center.z;
  }
  EXPECT_EQ(per_level, (std::map<int, int>{{0, 1}, {1, 9}, {2, 81}}));
}

TEST(SpdGenerators, TetraKeepsTheSurfaceAreaAndWindsOutward) {
  for (int n = 1; n <= 5; ++n) {
    const NffStatements st = read_statements(generate_spd("tetra", n));
    expect_counts(st, {1, 1, 0, power(4, n), 0, 0}, "tetra size " + std::to_string(n));
    // Four half-size copies have the area of the original: always that of the tetrahedron with
    // edge 2√2 (four equilateral triangles).
    double area = 0;
    for (const auto& t : st.polygons) area += triangle_area(t.vertices);
    EXPECT_NEAR(area, 4 * std::sqrt(3.0) / 4 * 8, 1e-6 * area) << n;
    // Each group of four triangles is one small tetrahedron; every face's normal (counter-
    // clockwise winding) points away from that tetrahedron's center.
    for (std::size_t k = 0; k + 3 < st.polygons.size(); k += 4) {
      std::set<std::tuple<double, double, double>> corners;
      for (std::size_t i = k; i < k + 4; ++i)
        for (const Vec3d& v : st.polygons[i].vertices) corners.insert({v.x, v.y, v.z});
      ASSERT_EQ(corners.size(), 4u);
      Vec3d center{};
      for (const auto& [x, y, z] : corners) center = center + Vec3d{x, y, z} * 0.25;
      for (std::size_t i = k; i < k + 4; ++i) {
        const auto& t = st.polygons[i].vertices;
        EXPECT_GT(dot(cross(t[1] - t[0], t[2] - t[0]), (t[0] + t[1] + t[2]) * (1.0 / 3) - center), 0) << "face " << i;
      }
    }
  }
  EXPECT_EQ(
      read_statements(generate_spd("tetra", 6)).view,
      view_block("1.02285 -3.17715 -2.17451", "-0.004103 -0.004103 0.216539", "-0.816497 -0.816497 0.816497", "1"));
}

TEST(SpdGenerators, RingsCountsAndRingsOfEqualSegments) {
  for (int n = 1; n <= 7; n += 2) {
    const NffStatements st = read_statements(generate_spd("rings", n));
    const long long objects = static_cast<long long>(n) * (n + 1) * (2 * n + 1) / 6;  // Σ d², d = 1 … n
    expect_counts(st, {3, 1 + 6 * objects, 30 * objects, 1, 0, 30 * objects}, "rings size " + std::to_string(n));
    // Every cylinder joins two neighbours of a regular pentagon of circumradius 1 / (1 + r):
    // length 2 sin 36° / (1 + r), and starts at a sphere of the same radius r = 0.07412.
    const double r = 0.07412, side = 2 * std::sin(std::acos(-1.0) / 5) / (1 + r);
    for (std::size_t k = 0; k < st.cones.size(); ++k) {
      const auto& c = st.cones[k];
      EXPECT_NEAR(distance(c.base, c.apex), side, 2e-4);  // %g: 6 digits of coordinates up to ~15
      EXPECT_EQ(c.base_radius, r);
      EXPECT_EQ(c.apex_radius, r);
      EXPECT_LT(distance(st.spheres[k].center, c.base), 1e-9);
    }
  }
  const double spread = 1 / std::sin(std::acos(-1.0) / 8);
  const std::string y = g(-spread);
  EXPECT_EQ(read_statements(generate_spd("rings", 7)).view,
            view_block(("-1 " + y + " 0.5").c_str(), ("-1 " + g(-spread + 1) + " 0.5").c_str(), "0 0 1", "1"));
}

TEST(SpdGenerators, TreeBranchesShrinkByTheDiameterRatio) {
  for (int n = 1; n <= 8; ++n) {
    const NffStatements st = read_statements(generate_spd("tree", n));
    expect_counts(st, {7, 2, power(2, n + 1) - 1, 1, 0, power(2, n + 1) - 1}, "tree size " + std::to_string(n));
  }
  const NffStatements st = read_statements(generate_spd("tree", 6));
  // Aono–Kunii with SPD's constants: a branch of level k has base radius 0.15 · 0.67^k and tip
  // radius 0.67 of that (a sphere of that radius caps it); its two children are 0.65 and 0.70 as
  // long, so of the 2^k branches of level k, C(k, a) have length 0.65^a · 0.70^(k−a).
  std::map<std::pair<int, int>, int> branches;  // (level, a) → count
  for (std::size_t k = 0; k < st.cones.size(); ++k) {
    const auto& c = st.cones[k];
    const int level = static_cast<int>(std::lround(std::log(c.base_radius / 0.15) / std::log(0.67)));
    EXPECT_NEAR(c.base_radius, 0.15 * std::pow(0.67, level), 1e-6);
    EXPECT_NEAR(c.apex_radius, 0.67 * c.base_radius, 1e-6);
    EXPECT_LT(distance(st.spheres[k].center, c.apex), 1e-9);
    EXPECT_EQ(st.spheres[k].radius, c.apex_radius);
    const double branch_length = distance(c.base, c.apex);
    int found = -1;
    for (int a = 0; a <= level; ++a)
      if (std::abs(branch_length - std::pow(0.65, a) * std::pow(0.70, level - a)) < 2e-5) found = a;
    ASSERT_GE(found, 0) << "branch " << k << " of level " << level << " has length " << branch_length;
    ++branches[{level, found}];
  }
  for (int level = 0; level <= 6; ++level) {
    int binomial = 1;  // C(level, a)
    for (int a = 0; a <= level; ++a) {
      EXPECT_EQ((branches[{level, a}]), binomial) << "level " << level << ", " << a << " short turns";
      binomial = binomial * (level - a) / (a + 1);
    }
  }
  EXPECT_EQ(st.cones[0].base, (Vec3d{0, 0, 0}));
  EXPECT_EQ(st.view, view_block("4.5 0.4 2", "0 0 1.5", "0 0 1", "1"));
}

TEST(SpdGenerators, MountCoversTheSquareAndItsGlassSpheresTouch) {
  for (int n = 1; n <= 6; ++n) {
    const NffStatements st = read_statements(generate_spd("mount", n));
    expect_counts(st, {1, 2, 4, power(2, 2 * n + 1), 0, 0}, "mount size " + std::to_string(n));
    // The triangles tile [−1, 1]² (projected area 4), on the grid of 2^n cells a side; the four
    // outer corners stay at height 0.
    double area = 0;
    for (const auto& polygon : st.polygons) {
      const auto& t = polygon.vertices;
      ASSERT_EQ(t.size(), 3u);
      area += 0.5 * std::abs(cross(Vec2d{t[1].x - t[0].x, t[1].y - t[0].y}, Vec2d{t[2].x - t[0].x, t[2].y - t[0].y}));
      for (const Vec3d& v : t) {
        const double cells = std::pow(2.0, n);
        EXPECT_NEAR((v.x + 1) / 2 * cells, std::round((v.x + 1) / 2 * cells), 1e-4);
        if (std::abs(v.x) == 1 && std::abs(v.y) == 1) {
          EXPECT_EQ(v.z, 0.0);
        }
      }
    }
    EXPECT_NEAR(area, 4.0, 1e-4) << n;
  }
  // A pyramid of four spheres of radius 0.17: every pair touches (center distance 0.34).
  const NffStatements st = read_statements(generate_spd("mount", 6));
  ASSERT_EQ(st.spheres.size(), 4u);
  for (std::size_t a = 0; a < 4; ++a) {
    EXPECT_EQ(st.spheres[a].radius, 0.17);
    for (std::size_t b = a + 1; b < 4; ++b)
      EXPECT_NEAR(distance(st.spheres[a].center, st.spheres[b].center), 0.34, 1e-5);
  }
  EXPECT_EQ(st.view, view_block("-1.6 1.6 1.7", "0 0 0", "0 0 1", "0.01"));
}

TEST(SpdGenerators, SizesOutsideMountsHashAreRefused) {
  std::ostringstream sink;
  spd::NffWriter writer(sink);
  EXPECT_THROW(spd::write_mount(writer, 8), Error);
  EXPECT_THROW(spd::write_mount(writer, 0), Error);
}

// The project's NFF reader loads every generated scene with the primitives the counts promise.
TEST(SpdGenerators, EverySceneLoadsInTheNffParser) {
  struct Expect {
    const char* name;
    std::size_t spheres, cones, polygons;
  };
  for (const Expect& e : {Expect{"balls", 7381, 0, 1}, Expect{"tetra", 0, 0, 4096}, Expect{"rings", 4200, 4200, 1},
                          Expect{"tree", 4095, 4095, 1}, Expect{"mount", 4, 0, 8192}}) {
    TextInput input = TextInput::from_string(std::string(e.name) + ".nff",
                                             generate_spd(e.name, spd::find_generator(e.name)->default_size));
    const raytrace::Scene scene = raytrace::parse_nff(input);
    EXPECT_EQ(scene.spheres.size(), e.spheres) << e.name;
    EXPECT_EQ(scene.cones.size(), e.cones) << e.name;
    EXPECT_EQ(scene.object_count, e.spheres + e.cones + e.polygons) << e.name;
    EXPECT_TRUE(scene.warnings.empty()) << e.name << ": " << (scene.warnings.empty() ? "" : scene.warnings[0]);
    EXPECT_EQ(scene.camera.width, 512) << e.name;
  }
}

// SPD's own files, generated by SPD 3.14 at the default sizes: ours must equal them byte for byte.
class SpdReference : public ::testing::TestWithParam<const char*> {};

TEST_P(SpdReference, EqualsSpdsOwnFile) {
  const auto path = cglab::testing::spd_reference_file(GetParam());
  if (!path) GTEST_SKIP() << cglab::testing::kNoSpdReference;
  const std::string ours = generate_spd(GetParam(), spd::find_generator(GetParam())->default_size);
  const std::string theirs = cglab::testing::read_whole_file(*path);
  if (ours == theirs) return;
  // Name the first line that differs.
  std::istringstream a(ours), b(theirs);
  std::string la, lb;
  int line = 1;
  while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
  FAIL() << GetParam() << ".nff differs from SPD's at line " << line << ": ours '" << la << "', SPD's '" << lb
         << "' (sizes " << ours.size() << " vs " << theirs.size() << ")";
}

INSTANTIATE_TEST_SUITE_P(spd, SpdReference,
                         ::testing::Values("balls", "gears", "mount", "rings", "teapot", "tetra", "tree"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });
