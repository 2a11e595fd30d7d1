// `cglab raster trace` as docs/reference.md, "Raster" specifies it, run as a separate
// process: every line's values against an independent computation from the vertex data (edge
// intersections and edge colors from the edges' equations, ⌈xL⌉ and ⌊xR⌋ in exact integer
// arithmetic, no DDA), and the traced spans against the pixels `cglab raster render` draws for
// the same triangle. Cases: both sides for L02, flat bottom, flat top, vertices outside the frame
// buffer and far away, thin slivers with empty lines, zero-area triangles, one point, nothing visible.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "raster_cli_support.h"
#include "support/json_reader.h"

namespace cglab::raster {
namespace {

using cglab::testing::Json;
using cglab::testing::JsonParser;
using testing::output_path;
using testing::pixel;
using testing::Result;
using testing::run;

struct Point {
  std::int64_t x, y;
  std::array<double, 3> color;
};

struct Case {
  std::string name;
  int width, height;
  std::array<Point, 3> v;
};

struct ExpectedLine {
  std::int64_t y;
  std::string edge_left;
  double x_left, x_right;
  std::int64_t first, last;
  std::array<double, 3> color_left, color_right;
};

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Where the edge a → b (a.y ≤ b.y) meets scan line y: x as the fraction numerator/denominator, and
// the color there by the spec's R = R_a + (R_b − R_a)·(y − y_a)/(y_b − y_a). A horizontal edge
// meets its own line at a, with a's color (the spec initializes an edge at its lower vertex).
struct EdgePoint {
  std::int64_t numerator, denominator;
  std::array<double, 3> color;
  double x() const { return double(numerator) / double(denominator); }
};
EdgePoint on_edge(const Point& a, const Point& b, std::int64_t y) {
  if (a.y == b.y) return {a.x, 1, a.color};
  const std::int64_t dy = b.y - a.y;
  const double s = double(y - a.y) / double(dy);
  EdgePoint p{a.x * dy + (b.x - a.x) * (y - a.y), dy, {}};
  for (int k = 0; k < 3; ++k) p.color[k] = a.color[k] + (b.color[k] - a.color[k]) * s;
  return p;
}

// The spec's algorithm, written out per line from the vertices (docs/reference.md's choices for the
// horizontal and zero-area cases).
std::vector<ExpectedLine> expected_lines(const Case& c) {
  std::array<Point, 3> v = c.v;
  std::stable_sort(v.begin(), v.end(), [](const Point& p, const Point& q) { return p.y < q.y; });
  std::vector<ExpectedLine> lines;
  const std::int64_t y_begin = std::max<std::int64_t>(v[0].y, 0), y_end = std::min<std::int64_t>(v[2].y, c.height - 1);
  if (v[0].y == v[2].y) {
    if (y_begin > y_end) return lines;
    std::array<Point, 3> by_x = v;
    std::stable_sort(by_x.begin(), by_x.end(), [](const Point& p, const Point& q) { return p.x < q.x; });
    lines.push_back(
        {v[0].y, "L12", double(by_x[0].x), double(by_x[2].x), by_x[0].x, by_x[2].x, by_x[0].color, by_x[2].color});
    return lines;
  }
  // L02 is left of vertex 1 when its x at y1 is less than x1 (both scaled by y2 − y0 > 0).
  const std::int64_t dy02 = v[2].y - v[0].y;
  const bool long_left = v[0].x * dy02 + (v[2].x - v[0].x) * (v[1].y - v[0].y) < v[1].x * dy02;
  for (std::int64_t y = y_begin; y <= y_end; ++y) {
    const bool first_half = y < v[1].y;
    const EdgePoint long_edge = on_edge(v[0], v[2], y);
    const EdgePoint short_edge = first_half ? on_edge(v[0], v[1], y) : on_edge(v[1], v[2], y);
    const EdgePoint& l = long_left ? long_edge : short_edge;
    const EdgePoint& r = long_left ? short_edge : long_edge;
    lines.push_back({y,
                     long_left    ? "L02"
                     : first_half ? "L01"
                                  : "L12",
                     l.x(), r.x(), ceil_div(l.numerator, l.denominator), floor_div(r.numerator, r.denominator), l.color,
                     r.color});
  }
  return lines;
}

std::string vertex_arguments(const Case& c) {
  std::string tri = " --tri=", colors = " --colors ";
  for (int k = 0; k < 3; ++k) {
    tri += (k ? "," : "") + std::to_string(c.v[std::size_t(k)].x) + "," + std::to_string(c.v[std::size_t(k)].y);
    for (int ch = 0; ch < 3; ++ch)
      colors += (k || ch ? "," : "") + std::to_string(int(c.v[std::size_t(k)].color[std::size_t(ch)]));
  }
  return " --size " + std::to_string(c.width) + "x" + std::to_string(c.height) + tri + colors;
}

void expect_color(const Json& json, const std::array<double, 3>& expected, const std::string& what) {
  ASSERT_EQ(json.size(), 3u) << what;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(json[k].number, expected[k], 1e-9) << what << " channel " << k;
}

const std::array<double, 3> kRed{250, 30, 20}, kGreen{40, 220, 30}, kBlue{20, 60, 240};

std::vector<Case> cases() {
  return {
      {"long edge right", 24, 30, {{{2, 1, kRed}, {20, 9, kGreen}, {7, 27, kBlue}}}},
      {"long edge left", 24, 30, {{{20, 1, kRed}, {3, 12, kGreen}, {15, 27, kBlue}}}},
      {"flat bottom", 24, 24, {{{3, 2, kRed}, {18, 2, kGreen}, {10, 20, kBlue}}}},
      {"flat top", 24, 24, {{{4, 3, kRed}, {2, 19, kGreen}, {21, 19, kBlue}}}},
      {"vertices outside", 32, 24, {{{-30, -20, kRed}, {50, 5, kGreen}, {10, 60, kBlue}}}},
      {"far vertices", 16, 12, {{{-1000000, -999999, kRed}, {1000000, 3, kGreen}, {5, 1000000, kBlue}}}},
      {"thin sliver", 8, 40, {{{1, 0, kRed}, {2, 17, kGreen}, {3, 39, kBlue}}}},
      {"input order unsorted", 20, 20, {{{9, 18, kBlue}, {1, 0, kRed}, {17, 7, kGreen}}}},
      {"zero area", 12, 16, {{{1, 1, kRed}, {4, 7, kGreen}, {7, 13, kBlue}}}},
      {"horizontal", 12, 8, {{{2, 5, kRed}, {9, 5, kGreen}, {5, 5, kBlue}}}},
      {"one point", 8, 8, {{{4, 4, kGreen}, {4, 4, kGreen}, {4, 4, kGreen}}}},
      {"above the frame buffer", 10, 10, {{{0, 20, kRed}, {5, 25, kGreen}, {3, 30, kBlue}}}},
  };
}

Json trace(const Case& c) {
  const Result r = run("raster trace" + vertex_arguments(c));
  EXPECT_EQ(r.status, 0) << c.name << ": " << r.output;
  return JsonParser::parse(r.output);
}

TEST(RasterTrace, EveryLineMatchesTheVertexData) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Json json = trace(c);
    ASSERT_EQ(json.size(), 1u);
    const Json& lines = json["lines"];
    const std::vector<ExpectedLine> expected = expected_lines(c);
    ASSERT_EQ(lines.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const Json& line = lines[k];
      const ExpectedLine& e = expected[k];
      const std::string at = "line y=" + std::to_string(e.y);
      EXPECT_EQ(line.size(), 10u) << at;
      EXPECT_EQ(line["y"].number, double(e.y)) << at;
      EXPECT_EQ(line["edge_left"].string, e.edge_left) << at;
      EXPECT_NEAR(line["xL"].number, e.x_left, 1e-9 * (1 + std::abs(e.x_left))) << at;
      EXPECT_NEAR(line["xR"].number, e.x_right, 1e-9 * (1 + std::abs(e.x_right))) << at;
      EXPECT_LE(line["xL"].number, line["xR"].number) << at;
      EXPECT_EQ(line["first"].number, double(e.first)) << at;
      EXPECT_EQ(line["last"].number, double(e.last)) << at;
      expect_color(line["color_L"], e.color_left, at + " color_L");
      expect_color(line["color_R"], e.color_right, at + " color_R");
      // Δ = (C_R − C_L)/(xR − xL) (0 where xR = xL); the start R_L + (⌈xL⌉ − xL)·Δ.
      const double width = e.x_right - e.x_left;
      std::array<double, 3> delta{}, start{};
      for (std::size_t ch = 0; ch < 3; ++ch) {
        delta[ch] = width > 0 ? (e.color_right[ch] - e.color_left[ch]) / width : 0.0;
        start[ch] = e.color_left[ch] + (double(e.first) - e.x_left) * delta[ch];
      }
      expect_color(line["delta"], delta, at + " delta");
      expect_color(line["start"], start, at + " start");
    }
  }
}

// The traced spans are exactly the pixels `raster render` sets, and each pixel's color is the
// span's start plus Δ per pixel (within the one level of rounding to bytes).
TEST(RasterTrace, SpansAgreeWithTheRenderedPixels) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Json json = trace(c);
    const std::string out = output_path("trace-agrees.png");
    const Result r = run("raster render" + vertex_arguments(c) + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const Image image = read_image(out);
    std::vector<const Json*> by_row(std::size_t(c.height), nullptr);
    for (const Json& line : json["lines"].array) {
      const int y = int(line["y"].number);
      ASSERT_TRUE(y >= 0 && y < c.height) << y;
      ASSERT_EQ(by_row[std::size_t(y)], nullptr) << "line " << y << " listed twice";
      by_row[std::size_t(y)] = &line;
    }
    const bool colored_through_middle = c.name == "horizontal";  // piecewise along the segment
    int set = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        const Json* line = by_row[std::size_t(y)];
        const bool in_span = line && x >= (*line)["first"].number && x <= (*line)["last"].number;
        const auto p = pixel(image, x, y);
        ASSERT_EQ(p[0] + p[1] + p[2] > 0, in_span) << x << "," << y;
        if (!in_span || colored_through_middle) continue;
        ++set;
        const double steps = x - (*line)["first"].number;
        for (std::size_t ch = 0; ch < 3; ++ch) {
          const double expected = (*line)["start"][ch].number + steps * (*line)["delta"][ch].number;
          EXPECT_LE(std::abs(p[ch] - expected), 1.0) << x << "," << y << " channel " << ch;
        }
      }
    if (c.name != "above the frame buffer" && !colored_through_middle) {
      EXPECT_GT(set, 0);
    }
  }
}

TEST(RasterTrace, NumbersHaveSeventeenSignificantDigits) {
  // L02 from (0,0) to (1,3) meets line 1 at x = 1/3, L01 toward (4,3) at 4/3.
  const Result r = run("raster trace --size 8x8 --tri 0,0,4,3,1,3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"xL\":0.33333333333333331"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"xR\":1.3333333333333333"), std::string::npos) << r.output;
}

TEST(RasterTrace, DefaultColorsAreRedGreenBlue) {
  const Json json = JsonParser::parse(run("raster trace --size 4x4 --tri 0,0,3,0,0,3").output);
  const Json& bottom = json["lines"][0];
  expect_color(bottom["color_L"], {255, 0, 0}, "color_L");
  expect_color(bottom["color_R"], {0, 255, 0}, "color_R");
  expect_color(json["lines"][3]["color_L"], {0, 0, 255}, "top");
}

TEST(RasterTrace, BadArgumentsAreOneLineErrors) {
  const std::string tri = " --tri 0,0,5,0,0,5";
  for (const std::string& bad :
       {std::string("raster trace --size 8x8"),                  // no --tri
        "raster trace --size 8x8" + tri + tri,                   // two triangles
        "raster trace --size 8x8" + tri + " -o x.png",           // -o is for render
        std::string("raster trace --size 8x8 --tri 0,0,5,0,0"),  // five numbers
        "raster trace --size 8x8" + tri + " --colors 1,2,3",
        std::string("raster trace --size 8x8 --tri 0,0,500000000,0,0,5"), "raster trace --size 8x0" + tri}) {
    const Result r = run(bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_LT(r.status, 128) << bad;
    EXPECT_EQ(r.output.rfind("cglab: ", 0), 0u) << bad << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << bad << ": " << r.output;
  }
}

}  // namespace
}  // namespace cglab::raster
