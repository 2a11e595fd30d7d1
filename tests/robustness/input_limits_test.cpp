// Hostile inputs in process ("Inputs", "Never print a non-finite number"): non-regular
// files refused at once, memory bounded by what a line or an image really holds, polygons
// triangulated in bounded time, curves and particles that cannot overflow. Each check compares
// with something computed here (file sizes, shoelace areas, analytic values), not the code's output.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/image.h"
#include "core/text_input.h"
#include "curves/bezier_curve.h"
#include "curves/curve_file.h"
#include "curves/forward_differences.h"
#include "particles/particle_config.h"
#include "particles/particle_system.h"
#include "particles/state_csv.h"
#include "raytrace/nff_parser.h"
#include "raytrace/polygon_triangulation.h"
#include "raytrace/scene_parser.h"
#include "support/scratch_folder.h"

namespace cglab {
namespace {

class InputLimits : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.at(name); }
  testing::ScratchFolder scratch_{"cglab-input-limits"};
};

// The message of the InputError `read` throws ("" if none).
template <class Read> std::string refusal(Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// A file of `line_bytes` bytes of "1 " on one line after `prefix`, written in pieces (the test
// itself must not hold it).
void write_long_line(const std::string& file, const std::string& prefix, std::size_t line_bytes,
                     const std::string& unit) {
  std::ofstream out(file, std::ios::binary);
  out << prefix;
  std::string piece;
  while (piece.size() < (1u << 20)) piece += unit;
  for (std::size_t written = 0; written < line_bytes; written += piece.size()) out << piece;
  out << "\n";
}

TEST_F(InputLimits, FifoDirectoryAndDevicesAreRefusedAtOnceByKind) {
  const std::string fifo = path("scene.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // No writer ever opens the FIFO: reading it would block forever.
  EXPECT_EQ(refusal([&] { raytrace::read_scene_file(fifo); }), fifo + ": not a regular file (a FIFO)");
  EXPECT_EQ(refusal([&] { read_image(fifo); }), fifo + ": not a regular file (a FIFO)");
  EXPECT_EQ(refusal([&] { curves::read_curve_file(scratch_.path().string()); }),
            scratch_.path().string() + ": not a regular file (a directory)");
  EXPECT_EQ(refusal([&] { particles::read_state_csv("/dev/urandom"); }),
            "/dev/urandom: not a regular file (a character device)");
  EXPECT_EQ(refusal([&] { TextInput::open("/dev/zero"); }), "/dev/zero: not a regular file (a character device)");
}

TEST_F(InputLimits, MissingFileGivesStrerrorAndNoLineZero) {
  const std::string missing = path("nothing.scene");
  EXPECT_EQ(refusal([&] { raytrace::read_scene_file(missing); }), missing + ": cannot open: No such file or directory");
  EXPECT_EQ(refusal([&] { read_image(missing); }), missing + ": cannot open: No such file or directory");
}

TEST_F(InputLimits, TwentyMegabyteOneLineScenesAndCsvAreRefusedInLittleMemory) {
  const std::string scene = path("line.scene"), csv = path("comma.csv");
  write_long_line(scene, "image ", 20u << 20, "1 ");
  write_long_line(csv, std::string(particles::kStateCsvHeader) + "\n", 20u << 20, ",");
  const long before = peak_rss_kb();
  EXPECT_NE(refusal([&] { raytrace::read_scene_file(scene); }).find(scene + ":1: line is longer than"),
            std::string::npos);
  EXPECT_NE(refusal([&] { particles::read_state_csv(csv); }).find(csv + ":2: line is longer than"), std::string::npos);
  EXPECT_NE(refusal([&] { curves::read_curve_file(scene); }).find(":1: line is longer than"), std::string::npos);
  // The old reader held the file, the line and a std::string per token: over 700 MB here.
  EXPECT_LT(peak_rss_kb() - before, 100 * 1024) << "peak resident memory grew by " << (peak_rss_kb() - before) << " kB";
}

TEST_F(InputLimits, TokenCountsAreBoundedByWhatAStatementHolds) {
  std::string line = "sphere";
  for (int i = 0; i < 100; ++i) line += " 1";
  const std::string scene = path("many.scene");
  std::ofstream(scene, std::ios::binary) << "image 4 4\n" << line << "\n";
  EXPECT_EQ(refusal([&] { raytrace::read_scene_file(scene); }),
            scene + ":2: more than 64 values on one line (the most this kind of file has on a line)");
}

TEST_F(InputLimits, PpmPaddedToTwoGigabytesReadsOnlyItsPixels) {
  const std::string ppm = path("padded.ppm");
  {
    std::ofstream out(ppm, std::ios::binary);
    out << "P6\n1 1\n255\n" << '\x10' << '\x20' << '\x30';
  }
  ASSERT_EQ(truncate(ppm.c_str(), off_t(2) << 30), 0);  // sparse: costs no disk
  const long before = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  const Image image = read_image(ppm);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(image.width, 1);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0x10, 0x20, 0x30}));
  EXPECT_LT(peak_rss_kb() - before, 64 * 1024);  // the old reader held all 2 GiB
  EXPECT_LT(seconds, 2.0);
}

// Big-endian 32-bit, for hand-built PNG chunks (CRCs are not checked by stb_image's reader).
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

TEST_F(InputLimits, PngBoundUsesTheRealChannelCountAndBitDepth) {
  // RGBA8 16384x16384 claims 1 GiB of pixels; 32 kB of deflate data can give at most 33 MB.
  std::string ihdr = be32(16384) + be32(16384) + std::string("\x08\x06\x00\x00\x00", 5);
  std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + ihdr + be32(0);
  png += be32(32768) + "IDAT" + std::string(32768, '\0') + be32(0);
  png += be32(0) + "IEND" + be32(0);
  const std::string file = path("claims.png");
  std::ofstream(file, std::ios::binary) << png;
  const long before = peak_rss_kb();
  EXPECT_NE(refusal([&] { read_image(file); }).find(file + ": image data is truncated"), std::string::npos);
  EXPECT_LT(peak_rss_kb() - before, 64 * 1024);  // the old 1-bit-per-pixel bound let stb allocate 1 GiB
}

// Shoelace area of a 2D polygon (z = 0), and the signed z-area of the triangles.
double shoelace(const std::vector<Vec3d>& v) {
  double a = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a += v[i].x * v[(i + 1) % v.size()].y - v[(i + 1) % v.size()].x * v[i].y;
  return a / 2;
}
double triangle_area(const std::vector<Vec3d>& v, const std::vector<std::array<int, 3>>& tris) {
  double a = 0;
  for (const auto& t : tris) {
    const Vec3d &p = v[static_cast<std::size_t>(t[0])], &q = v[static_cast<std::size_t>(t[1])],
                &r = v[static_cast<std::size_t>(t[2])];
    a += cross(q - p, r - p).z / 2;
  }
  return a;
}
// Even-odd point-in-polygon, independent of the triangulator.
bool inside(const std::vector<Vec3d>& v, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if ((v[i].y > y) != (v[j].y > y) && x < (v[j].x - v[i].x) * (y - v[i].y) / (v[j].y - v[i].y) + v[i].x) in = !in;
  return in;
}

std::vector<Vec3d> star(std::size_t n, double inner, double turns = 1) {
  std::vector<Vec3d> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * turns * static_cast<double>(i) / static_cast<double>(n),
                 r = i % 2 ? inner : 1.0;
    v.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  return v;
}

template <class F> double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(PolygonTriangulation, HundredThousandVerticesConvexAndStarInUnderFiveSeconds) {
  for (const double inner : {1.0, 0.5}) {  // a regular 10^5-gon (convex), then a star (half reflex)
    SCOPED_TRACE(inner);
    const auto v = star(100000, inner);
    std::vector<std::array<int, 3>> tris;
    EXPECT_LT(seconds_of([&] { tris = raytrace::triangulate_polygon(v); }), 5.0);  // old: 43 s and 61 s
    EXPECT_EQ(tris.size(), v.size() - 2);
    EXPECT_NEAR(triangle_area(v, tris), shoelace(v), 1e-9 * std::abs(shoelace(v)));
    for (std::size_t k = 0; k < tris.size(); k += 997) {  // a sample: every triangle's centroid inside
      const auto& t = tris[k];
      const Vec3d c =
          (v[static_cast<std::size_t>(t[0])] + v[static_cast<std::size_t>(t[1])] + v[static_cast<std::size_t>(t[2])]) /
          3.0;
      EXPECT_TRUE(inside(v, c.x, c.y)) << k;
    }
  }
}

TEST(PolygonTriangulation, CombsAndSpiralsCoveredExactly) {
  // A comb with 2000 teeth (concave; 4002 vertices) and a square spiral corridor.
  std::vector<Vec3d> comb = {{0, 0, 0}, {2000, 0, 0}};
  for (int i = 1999; i >= 0; --i)
    comb.insert(comb.end(), {{i + 1.0, 3, 0}, {i + 0.5, 3, 0}, {i + 0.5, 1, 0}, {i + 0.0, 1, 0}});
  comb.pop_back();  // (0, 1) lies on the closing edge
  std::vector<std::array<int, 3>> tris;
  EXPECT_LT(seconds_of([&] { tris = raytrace::triangulate_polygon(comb); }), 5.0);
  EXPECT_NEAR(triangle_area(comb, tris), shoelace(comb), 1e-9 * shoelace(comb));
  for (const auto& t : tris) {
    const Vec3d c = (comb[static_cast<std::size_t>(t[0])] + comb[static_cast<std::size_t>(t[1])] +
                     comb[static_cast<std::size_t>(t[2])]) /
                    3.0;
    ASSERT_TRUE(inside(comb, c.x, c.y)) << c.x << "," << c.y;
    ASSERT_GT(cross(comb[static_cast<std::size_t>(t[1])] - comb[static_cast<std::size_t>(t[0])],
                    comb[static_cast<std::size_t>(t[2])] - comb[static_cast<std::size_t>(t[0])])
                  .z,
              0);
  }
}

TEST(PolygonTriangulation, SelfOverlappingPolygonsAreQuick) {
  // A circle wound twice (the old clipper: 20 s at 4000 vertices): covered twice over, as its
  // shoelace area says, in well under a second.
  const auto twice = star(8000, 1.0, 2);
  std::vector<std::array<int, 3>> tris;
  EXPECT_LT(seconds_of([&] { tris = raytrace::triangulate_polygon(twice); }), 1.0);
  EXPECT_NEAR(triangle_area(twice, tris), shoelace(twice), 1e-9 * shoelace(twice));
  EXPECT_NEAR(shoelace(twice), 2 * std::numbers::pi, 1e-5);
  // Random vertices (a polygon crossing itself everywhere): triangulated or refused, quickly.
  std::vector<Vec3d> scribble;
  std::uint64_t state = 12345;
  auto next = [&] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 11; };
  for (int i = 0; i < 10000; ++i)
    scribble.push_back({static_cast<double>(next() % 100000), static_cast<double>(next() % 100000), 0});
  EXPECT_LT(seconds_of([&] {
              try {
                raytrace::triangulate_polygon(scribble);
              } catch (const Error&) {
              }
            }),
            5.0);
}

TEST(PolygonTriangulation, NffPolygonBeyondTheWorkBoundIsRefusedWithItsLine) {
  std::string nff =
      "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\nf 1 0 0 1 0 0 0 1\np 10000\n";
  std::uint64_t state = 99;
  auto next = [&] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 11; };
  for (int i = 0; i < 10000; ++i)
    nff += std::to_string(next() % 100000) + " " + std::to_string(next() % 100000) + " 0\n";
  TextInput in = TextInput::from_string("scribble.nff", nff);
  try {
    raytrace::parse_nff(in);
    SUCCEED() << "triangulated (a cover), which the bound also allows";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 9) << e.what();
    EXPECT_NE(std::string(e.what()).find("too complex to triangulate"), std::string::npos) << e.what();
  }
}

TEST(NonFiniteOutput, CurveValuesBeyondTheLimitAreRefusedWithTheirLine) {
  EXPECT_EQ(refusal([] { curves::parse_curve_text("c.curve", "1 2\n3 1e308\n5 6\n"); }),
            "c.curve:2: value 1e308 is too large for a curve (at most 1e300 in magnitude, so that its cubic "
            "coefficients and samples stay finite)");
  // At the limit, a constant curve samples to its constant exactly, both ways.
  const curves::BezierCurve curve(curves::parse_curve_text("c.curve", "-1e300\n-1e300\n-1e300\n"));
  curves::ForwardDifferences differences;
  for (std::size_t s = 0; s < curve.segment_count(); ++s) {
    differences.start(curve.coefficients(s), 7);
    for (int j = 0; j <= 7; ++j) {
      EXPECT_EQ(curve.evaluate(s, j / 7.0)[0], -1e300);
      EXPECT_EQ(differences.value()[0], -1e300);
      if (j < 7) differences.advance();
    }
  }
}

TEST(NonFiniteOutput, ParticleEmissionThatWouldOverflowIsRefusedNamingTheLaterKey) {
  particles::ParticleParameters p;
  particles::SettingOrigins origins;
  particles::parse_config_text("p.config", "velocity 1e308 0 0\n# spread next\nvelocity_spread 1e308\n", p, &origins);
  EXPECT_NE(
      refusal([&] { particles::validate(p, &origins); }).find("p.config:3: velocity (1e+308) plus velocity_spread"),
      std::string::npos);
  particles::ParticleParameters q;
  particles::SettingOrigins q_origins;
  particles::parse_config_text("q.config", "life_min 500\n\nlife_max 100\n", q, &q_origins);
  EXPECT_EQ(refusal([&] { particles::validate(q, &q_origins); }),
            "q.config:3: life_min (500) must not exceed life_max (100)");
  particles::apply_assignment(q, "life_min=300", &q_origins);  // given after the file: named as --set
  try {
    particles::validate(q, &q_origins);
    FAIL() << "life_min 300 > life_max 100 accepted";
  } catch (const InputError& e) {
    FAIL() << "a --set named as a file line: " << e.what();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--set life_min=300: life_min (300) must not exceed life_max (100)");
  }
  particles::ParticleParameters m;
  particles::apply_assignment(m, "mass=1e308");
  particles::apply_assignment(m, "mass_spread=0.9");
  EXPECT_THROW(particles::validate(m), Error);
}

TEST(NonFiniteOutput, ParticlesFlyingPastAnyFarLimitAreReemittedNotInfinite) {
  particles::ParticleParameters p;
  for (const char* a : {"far=1e300", "dt=1e300", "k1=0", "k2=0", "velocity=1e150,0,0", "velocity_spread=0", "count=64"})
    particles::apply_assignment(p, a);
  particles::validate(p);
  particles::ParticleSystem system(p, 7);
  for (int step = 0; step < 5; ++step) {
    system.step();
    const auto& s = system.state();
    for (std::size_t i = 0; i < s.size(); ++i)
      ASSERT_TRUE(std::isfinite(s.px[i]) && std::isfinite(s.py[i]) && std::isfinite(s.pz[i]))
          << "step " << step << " particle " << i;
  }
}

TEST_F(InputLimits, ByteOrderMarkAndEscapedEchoes) {
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(curves::parse_curve_text("b.curve", bom + "1\n2\n3\n").size(), 3u);
  particles::ParticleParameters p;
  particles::parse_config_text("b.config", bom + "dt 0.5\n", p);
  EXPECT_EQ(p.dt, 0.5);
  EXPECT_EQ(particles::parse_state_csv("b.csv", bom + std::string(particles::kStateCsvHeader) + "\n0,1,2,3,4,5,6,1,9\n")
                .size(),
            1u);
  // An escape sequence and a stray byte in a keyword come back as \xNN, never raw.
  const std::string message = refusal([] {
    TextInput in = TextInput::from_string("e.scene", "\x1b[2J\xff\n");
    raytrace::parse_scene(in);
  });
  EXPECT_EQ(message,
            "e.scene:1: unknown keyword '\\x1B[2J\\xFF' (expected image, frustum, lookat, background, ambient, light, "
            "material, sphere, plane or triangle)");
}

}  // namespace
}  // namespace cglab
