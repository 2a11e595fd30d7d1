// `cglab raytrace ray` (docs/raytrace-scenes.md, "A ray you supply"; Assignment 4 Part I item 1),
// run as a separate process on scenes written here and checked against the textbook's equation
// computed directly in this file: A = d·d, B = 2 d·(o − c), C = (o − c)·(o − c) − R²,
// discriminant B² − 4AC, roots (−B ∓ √(B² − 4AC)) / 2A; the plane's root (offset − n·o)/(n·d); the
// triangle's by Möller–Trumbore; the closest root > 0 with its point and normal. Then text mode
// and the usage errors.
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/json_reader.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace {

namespace testing = cglab::testing;
using testing::Json;
using testing::JsonParser;
using V3 = std::array<double, 3>;

// A file of this test's own scratch folder.
std::string file_in(const testing::ScratchFolder& folder, const char* name) { return (folder.path() / name).string(); }

// Writes a scene file there: a camera and one material `m`, then `objects`; returns its path.
std::string scene_file(const testing::ScratchFolder& folder, const char* name, const std::string& objects) {
  const std::string path = file_in(folder, name);
  testing::write_whole_file(path,
                            "image 64 48\nfrustum -0.4 0.4 -0.3 0.3 1\nlookat 0 0 8  0 0 0  0 1 0\n"
                            "material m ka 0.2 0.2 0.2 kd 0.5 0.5 0.5\n" +
                                objects);
  return path;
}

V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 along(V3 o, V3 d, double t) { return {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
std::string text(V3 v) {
  std::ostringstream s;
  s.precision(17);
  s << v[0] << "," << v[1] << "," << v[2];
  return s.str();
}
V3 vec(const Json& json) { return {json[0].number, json[1].number, json[2].number}; }

struct TestSphere {
  V3 center;
  double radius;
};
struct Expected {
  std::optional<double> discriminant;
  std::vector<double> roots;
};

Expected sphere_equation(const TestSphere& s, V3 o, V3 d) {
  const V3 oc = sub(o, s.center);
  const double a = dot(d, d), b = 2 * dot(d, oc), c = dot(oc, oc) - s.radius * s.radius;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return {disc, {}};
  return {disc, {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}};
}

// Möller–Trumbore: o + t d = v0 + u e1 + v e2.
std::vector<double> triangle_root(const std::array<V3, 3>& v, V3 o, V3 d) {
  const V3 e1 = sub(v[1], v[0]), e2 = sub(v[2], v[0]), p = cross(d, e2);
  const double det = dot(e1, p);
  if (std::abs(det) < 1e-14) return {};
  const V3 s = sub(o, v[0]), q = cross(s, e1);
  const double u = dot(s, p) / det, w = dot(d, q) / det;
  if (u < 0 || w < 0 || u + w > 1) return {};
  return {dot(e2, q) / det};
}

double tolerance(double magnitude) { return 1e-9 * std::max(1.0, std::abs(magnitude)); }

TEST(RaytraceRayCli, RandomRaysAgainstTheTextbookEquations) {
  const testing::ScratchFolder folder("cglab-raytrace-ray");
  std::mt19937 rng(4150515);
  std::uniform_real_distribution<double> coordinate(-3, 3), radius(0.3, 1.2), scale(0.2, 3);
  std::vector<TestSphere> spheres;
  std::string scene = "light 4 6 5  1 1 1\n";
  for (int i = 0; i < 6; ++i) {
    spheres.push_back({{coordinate(rng), coordinate(rng), coordinate(rng)}, radius(rng)});
    scene += "sphere " + std::to_string(spheres.back().center[0]) + " " + std::to_string(spheres.back().center[1]) +
             " " + std::to_string(spheres.back().center[2]) + " " + std::to_string(spheres.back().radius) + " m\n";
  }
  // std::to_string keeps 6 decimals: read the spheres back the way the file has them.
  for (auto& s : spheres) {
    for (double& x : s.center) x = std::stod(std::to_string(x));
    s.radius = std::stod(std::to_string(s.radius));
  }
  scene += "plane 0 1 0 -3.5 m\n";  // id 7: y = −3.5
  const std::array<V3, 3> triangle{V3{-4, -2, -4}, V3{4, -2, -4}, V3{0, 4, -4}};
  scene += "triangle -4 -2 -4  4 -2 -4  0 4 -4 m\n";  // id 8
  const std::string path = scene_file(folder, "random.scene", scene);

  int hits = 0, misses = 0, sphere_roots = 0;
  for (int r = 0; r < 30; ++r) {
    const V3 o{coordinate(rng) * 2, coordinate(rng) * 2, 6 + coordinate(rng)};
    V3 d;
    if (r % 3 != 2) {  // at a sphere's centre, nudged: mostly hits
      const TestSphere& s = spheres[static_cast<std::size_t>(r) % spheres.size()];
      const V3 to = sub({s.center[0] + coordinate(rng) / 4, s.center[1] + coordinate(rng) / 4, s.center[2]}, o);
      const double k = scale(rng);
      d = {to[0] * k, to[1] * k, to[2] * k};
    } else {
      d = {coordinate(rng), coordinate(rng), coordinate(rng)};
    }
    const auto result =
        testing::run_cglab("raytrace ray '" + path + "' --origin " + text(o) + " --direction " + text(d) + " --json",
                           file_in(folder, "run"));
    ASSERT_EQ(result.status, 0) << result.err;
    const Json json = JsonParser::parse(result.out);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(vec(json["origin"])[static_cast<std::size_t>(i)], o[static_cast<std::size_t>(i)], 1e-12);
      EXPECT_NEAR(vec(json["direction"])[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(i)], 1e-12);
    }
    const Json& objects = json["objects"];
    ASSERT_EQ(objects.size(), 8u) << result.out;

    std::vector<Expected> expected;
    for (const auto& s : spheres) expected.push_back(sphere_equation(s, o, d));
    expected.push_back(
        {std::nullopt, dot({0, 1, 0}, d) != 0 ? std::vector<double>{(-3.5 - o[1]) / d[1]} : std::vector<double>{}});
    expected.push_back({std::nullopt, triangle_root(triangle, o, d)});
    const char* kinds[] = {"sphere", "sphere", "sphere", "sphere", "sphere", "sphere", "plane", "triangle"};

    double closest = std::numeric_limits<double>::infinity();
    int closest_id = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      const Json& object = objects[k];
      const Expected& e = expected[k];
      SCOPED_TRACE("ray " + std::to_string(r) + ", object " + std::to_string(k + 1));
      EXPECT_EQ(object["id"].number, static_cast<double>(k + 1));
      EXPECT_EQ(object["kind"].string, kinds[k]);
      if (e.discriminant) {
        ASSERT_EQ(object["discriminant"].type, Json::Type::Number);
        EXPECT_NEAR(object["discriminant"].number, *e.discriminant, tolerance(dot(d, d) * 100));
        if (std::abs(*e.discriminant) < 1e-6) continue;  // grazing: the root count is rounding's call
      } else {
        EXPECT_EQ(object["discriminant"].type, Json::Type::Null);
      }
      ASSERT_EQ(object["roots"].size(), e.roots.size()) << result.out;
      bool hit = false;
      for (std::size_t i = 0; i < e.roots.size(); ++i) {
        EXPECT_NEAR(object["roots"][i].number, e.roots[i], tolerance(e.roots[i]) * 1e3);
        if (e.roots[i] > 0 && !hit) {
          hit = true;
          if (e.roots[i] < closest) closest = e.roots[i], closest_id = static_cast<int>(k + 1);
        }
      }
      sphere_roots += e.discriminant ? static_cast<int>(e.roots.size()) : 0;
      EXPECT_EQ(object["hit"].boolean, hit);
    }
    if (closest_id == 0) {
      ++misses;
      EXPECT_EQ(json["hit"].type, Json::Type::Null) << result.out;
      continue;
    }
    ++hits;
    const Json& h = json["hit"];
    ASSERT_EQ(h.type, Json::Type::Object) << result.out;
    EXPECT_EQ(h["id"].number, closest_id);
    EXPECT_NEAR(h["t"].number, closest, tolerance(closest) * 1e3);
    const V3 p = along(o, d, closest), point = vec(h["point"]), normal = vec(h["normal"]);
    V3 want_normal{0, 1, 0};
    if (closest_id <= 6) {
      const TestSphere& s = spheres[static_cast<std::size_t>(closest_id - 1)];
      const V3 n = sub(p, s.center);
      want_normal = {n[0] / s.radius, n[1] / s.radius, n[2] / s.radius};  // the spec's (p − c)/R
    } else if (closest_id == 8) {
      want_normal = {0, 0, 1};
    }
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(point[i], p[i], 1e-6);
      EXPECT_NEAR(normal[i], want_normal[i], 1e-6);
    }
  }
  EXPECT_GT(hits, 15);
  EXPECT_GT(misses, 0);
  EXPECT_GT(sphere_roots, 20);
}

TEST(RaytraceRayCli, FromInsideASphereTheHitIsTheSecondRootAndTextModeSaysSo) {
  const testing::ScratchFolder folder("cglab-raytrace-ray");
  const std::string path = scene_file(folder, "inside.scene", "sphere 0 0 0 2 m\nsphere 0 0 10 1 m\n");
  // o = 0, d = (0, 0, 0.5): A = 0.25, B = 0, C = −4; discriminant 4; roots ∓4; behind: 9 ± 1 → 18, 22.
  const auto json_run =
      testing::run_cglab("raytrace ray '" + path + "' --origin 0,0,0 --direction 0,0,0.5 --json", file_in(folder, "r"));
  ASSERT_EQ(json_run.status, 0) << json_run.err;
  const Json json = JsonParser::parse(json_run.out);
  EXPECT_DOUBLE_EQ(json["objects"][0]["discriminant"].number, 4);
  EXPECT_DOUBLE_EQ(json["objects"][0]["roots"][0].number, -4);
  EXPECT_DOUBLE_EQ(json["objects"][0]["roots"][1].number, 4);
  EXPECT_DOUBLE_EQ(json["objects"][1]["roots"][0].number, 18);
  EXPECT_DOUBLE_EQ(json["objects"][1]["roots"][1].number, 22);
  EXPECT_EQ(json["hit"]["id"].number, 1);
  EXPECT_DOUBLE_EQ(json["hit"]["t"].number, 4);
  EXPECT_DOUBLE_EQ(vec(json["hit"]["normal"])[2], 1);
  const auto text_run =
      testing::run_cglab("raytrace ray '" + path + "' --origin 0,0,0 --direction 0,0,0.5", file_in(folder, "r"));
  ASSERT_EQ(text_run.status, 0) << text_run.err;
  for (const char* line : {"object 1 (sphere): discriminant B^2 - 4AC = 4, roots t = -4, 4; hit at t = 4",
                           "object 2 (sphere): discriminant B^2 - 4AC = 1, roots t = 18, 22; hit at t = 18",
                           "closest hit: object 1 at t = 4, point (0, 0, 2), normal (0, 0, 1)"})
    EXPECT_NE(text_run.out.find(line), std::string::npos) << line << "\n" << text_run.out;
  // Pointed away: both spheres' roots are behind or missed; no hit.
  const auto away =
      testing::run_cglab("raytrace ray '" + path + "' --origin 0,0,5 --direction 0,1,0 --json", file_in(folder, "r"));
  ASSERT_EQ(away.status, 0) << away.err;
  EXPECT_EQ(JsonParser::parse(away.out)["hit"].type, Json::Type::Null);
}

TEST(RaytraceRayCli, BadRaysAreUsageErrorsAndABadSceneNamesItsLine) {
  const testing::ScratchFolder folder("cglab-raytrace-ray");
  const std::string path = scene_file(folder, "one.scene", "sphere 0 0 0 1 m\n");
  for (const char* arguments :
       {"--origin 0,0,5", "--direction 0,0,-1", "--origin 0,0 --direction 0,0,-1", "--origin 0,0,5 --direction 0,0,0",
        "--origin 0,0,x --direction 0,0,-1", "--origin 0,0,5 --direction 0,nan,-1"}) {
    const auto r = testing::run_cglab("raytrace ray '" + path + "' " + arguments, file_in(folder, "e"));
    EXPECT_EQ(r.status, 2) << arguments << ": " << r.err;
    EXPECT_EQ(r.err.rfind("cglab: ", 0), 0u) << r.err;
  }
  const std::string bad = file_in(folder, "bad.scene");
  testing::write_whole_file(bad, "image 64 48\nsphere 0 0 0 oops m\n");
  const auto r =
      testing::run_cglab("raytrace ray '" + bad + "' --origin 0,0,5 --direction 0,0,-1", file_in(folder, "e"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("bad.scene:2:"), std::string::npos) << r.err;
}

}  // namespace
