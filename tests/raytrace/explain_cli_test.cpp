// `cglab raytrace explain` as docs/reference.md, "Ray casting" specifies it, run as a separate
// process: on every example scene and an NFF scene, for many pixels, the explained value equals
// `raytrace render`'s PNG at --spp 1 and the hit id its --ids map, and every node's color is the
// sum of its own terms (recomputed here from the JSON); then cases built here and checked
// analytically — the terms of one lit point, a light shadowed by a sphere, Snell's law at a glass
// sphere, and total internal reflection of a grazing ray inside one.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/image.h"
#include "support/json_reader.h"
#include "support/run_command.h"

namespace {

using cglab::testing::Json;
using cglab::testing::JsonParser;
using cglab::testing::run_cglab;
using cglab::testing::write_whole_file;
using V3 = std::array<double, 3>;

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cglab_raytrace_explain_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

V3 vec(const Json& json) {
  EXPECT_EQ(json.size(), 3u);
  return {json[0].number, json[1].number, json[2].number};
}
V3 add(V3 a, V3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 mul(V3 a, V3 b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
V3 scale(V3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 unit(V3 a) { return scale(a, 1 / norm(a)); }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

void expect_near(V3 actual, V3 expected, double tolerance, const std::string& what) {
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << what << " [" << k << "]";
}

Json explain(const std::string& scene, int i, int j, const std::string& extra = "") {
  const auto r =
      run_cglab("raytrace explain '" + scene + "' --pixel " + std::to_string(i) + "," + std::to_string(j) + extra,
                scratch("explain"));
  EXPECT_EQ(r.status, 0) << r.err;
  return JsonParser::parse(r.out);
}

// What the test knows of a scene from its text: the background and the number of lights.
struct SceneFacts {
  V3 background{0, 0, 0};
  std::size_t lights = 0;
};
SceneFacts facts(const std::string& path) {
  SceneFacts f;
  std::ifstream in(path);
  std::string line;
  const bool nff = path.ends_with(".nff");
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == (nff ? "b" : "background")) words >> f.background[0] >> f.background[1] >> f.background[2];
    if (key == (nff ? "l" : "light")) ++f.lights;
  }
  return f;
}

// Checks one node and its subtree: the contract's structure, the geometry of its hit, and its
// color as the sum of its terms. Returns the number of nodes.
int check_node(const Json& node, const std::string& kind, int depth, const SceneFacts& scene,
               const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_EQ(node["kind"].string, kind);
  EXPECT_EQ(node["depth"].number, depth);
  EXPECT_LE(depth, 5);
  const V3 origin = vec(node["origin"]), direction = vec(node["direction"]);
  const V3 color = vec(node["color"]);
  if (node["hit"].type == Json::Type::Null) {
    expect_near(color, scene.background, 0, "a miss has the background's color");
    EXPECT_EQ(node["reflect"].type, Json::Type::Null);
    EXPECT_EQ(node["transmit"].type, Json::Type::Null);
    return 1;
  }
  const Json& hit = node["hit"];
  EXPECT_GE(hit["id"].number, 1);
  const double t = hit["t"].number;
  EXPECT_GT(t, 0);
  const V3 point = vec(hit["point"]), normal = vec(hit["normal"]);
  const double size = 1 + norm(point);
  expect_near(point, add(origin, scale(direction, t)), 1e-9 * size, "point = origin + t·direction");
  EXPECT_NEAR(norm(normal), 1, 1e-12);
  EXPECT_LE(dot(normal, direction), 1e-12 * norm(direction)) << "the normal faces the ray";

  V3 sum = vec(node["ambient"]);
  const Json& lights = node["lights"];
  EXPECT_EQ(lights.size(), scene.lights);
  for (std::size_t k = 0; k < lights.size(); ++k) {
    const Json& light = lights[k];
    EXPECT_EQ(light["index"].number, double(k));
    const V3 diffuse = vec(light["diffuse"]), specular = vec(light["specular"]);
    if (!light["visible"].boolean) {
      expect_near(diffuse, {0, 0, 0}, 0, "no diffuse from a light not visible");
      expect_near(specular, {0, 0, 0}, 0, "no specular from a light not visible");
    }
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_GE(diffuse[c], 0);
      EXPECT_GE(specular[c], 0);
    }
    sum = add(sum, add(diffuse, specular));
  }
  int nodes = 1;
  for (const char* branch : {"reflect", "transmit"}) {
    const Json& secondary = node[branch];
    if (secondary.type == Json::Type::Null) continue;
    EXPECT_LT(depth, 5) << "a depth-5 ray spawns nothing";
    const bool tir = std::string(branch) == "transmit" && secondary["total_internal_reflection"].boolean;
    const std::string child_kind = std::string(branch) == "reflect" || tir ? "reflect" : "refract";
    const Json& child = secondary["ray"];
    nodes += check_node(child, child_kind, depth + 1, scene, where + "/" + branch);
    // The secondary ray leaves from (near) the hit point.
    expect_near(vec(child["origin"]), point, 1e-6 * size, std::string(branch) + " ray origin");
    sum = add(sum, mul(vec(secondary["weight"]), vec(child["color"])));
  }
  expect_near(color, sum, 1e-12 * (1 + norm(sum)), "color = ambient + Σ(diffuse + specular) + weight·child colors");
  return nodes;
}

int byte(double c) { return int(std::lround(255 * std::clamp(c, 0.0, 1.0))); }

// Explains pixels on a grid over the image and checks each against the render and its terms.
// `mirrors_or_glass`: the grid must meet secondary rays.
void check_against_render(const std::string& scene, bool mirrors_or_glass) {
  SCOPED_TRACE(scene);
  const std::string png = scratch("render.png"), ids = scratch("ids.png");
  const auto r = run_cglab("raytrace render '" + scene + "' -o '" + png + "' --ids '" + ids + "'", scratch("render"));
  ASSERT_EQ(r.status, 0) << r.err;
  const cglab::Image image = cglab::read_image(png);
  int w = 0, h = 0;
  const auto id_map = cglab::read_png_gray16(ids, &w, &h);
  const SceneFacts scene_facts = facts(scene);
  int hits = 0, secondary = 0;
  for (int gy = 0; gy < 5; ++gy)
    for (int gx = 0; gx < 6; ++gx) {
      const int i = (gx * (w - 1)) / 5, j = (gy * (h - 1)) / 4;
      const Json json = explain(scene, i, j);
      const std::string at = "pixel " + std::to_string(i) + "," + std::to_string(j);
      EXPECT_EQ(json["pixel"][0].number, i) << at;
      EXPECT_EQ(json["pixel"][1].number, j) << at;
      const std::uint8_t* p = image.at(i, h - 1 - j);  // PNG row 0 is the top, j = H − 1
      const V3 clamped = vec(json["color"]), unclamped = vec(json["ray"]["color"]);
      for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(json["value"][c].number, p[c]) << at << " channel " << c << ": the render's value";
        EXPECT_EQ(clamped[c], std::clamp(unclamped[c], 0.0, 1.0)) << at;
        EXPECT_EQ(byte(clamped[c]), p[c]) << at;
      }
      const Json& hit = json["ray"]["hit"];
      const int id = hit.type == Json::Type::Null ? 0 : int(hit["id"].number);
      EXPECT_EQ(id, id_map[std::size_t(h - 1 - j) * std::size_t(w) + std::size_t(i)]) << at << ": the --ids id";
      hits += id != 0;
      secondary += check_node(json["ray"], "eye", 1, scene_facts, at) - 1;
    }
  EXPECT_GT(hits, 0);
  if (mirrors_or_glass) {
    EXPECT_GT(secondary, 0);
  }
}

TEST(RaytraceExplain, EqualsTheRenderOnEveryExampleScene) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CGLAB_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".scene") continue;
    const std::string name = entry.path().stem().string();
    check_against_render(entry.path().string(), name == "glass" || name == "mirrors");
    ++scenes;
  }
  EXPECT_GE(scenes, 4);
}

TEST(RaytraceExplain, EqualsTheRenderOnAnNffScene) {
  const std::string scene = scratch("small.nff");
  write_whole_file(scene,
                   "v\nfrom 0 0.5 5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 40 30\n"
                   "b 0.2 0.3 0.4\n"
                   "l 3 4 5\nl -3 4 5\n"
                   "f 1 0.2 0.1 0.6 0.4 20 0 0\n"
                   "s 0 0 0 1\n"
                   "f 0.9 0.9 1 0.05 0.1 30 0.85 1.5\n"
                   "s 0.9 0.4 1.6 0.45\n"
                   "f 0.3 0.8 0.3 0.8 0.2 5 0 0\n"
                   "p 4\n-4 -1 -4\n4 -1 -4\n4 -1 4\n-4 -1 4\n");
  check_against_render(scene, true);
}

TEST(RaytraceExplain, MoreSamplesAverageAsTheRenderDoes) {
  const std::string scene = CGLAB_SOURCE_DIR "/scenes/glass.scene", png = scratch("spp4.png");
  ASSERT_EQ(run_cglab("raytrace render '" + scene + "' -o '" + png + "' --spp 4", scratch("spp")).status, 0);
  const cglab::Image image = cglab::read_image(png);
  for (const auto& [i, j] : {std::pair{160, 120}, {100, 60}, {250, 200}, {10, 5}}) {
    const Json json = explain(scene, i, j, " --spp 4");
    ASSERT_EQ(json["samples"].size(), 4u);
    V3 mean{0, 0, 0};
    for (const Json& sample : json["samples"].array) mean = add(mean, scale(vec(sample["color"]), 0.25));
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(json["value"][c].number, image.at(i, image.height - 1 - j)[c]) << i << "," << j;
      EXPECT_NEAR(json["color"][c].number, std::clamp(mean[c], 0.0, 1.0), 1e-12);
    }
  }
}

// The center pixel of an odd-sized image looks exactly along f (docs/reference.md's pixel mapping).
std::string camera(const std::string& eye, const std::string& center) {
  return "image 5 5\nfrustum -0.1 0.1 -0.1 0.1 1\nlookat " + eye + "  " + center + "  0 1 0\n";
}

// A floor point straight below a sphere: light 0 above the sphere is shadowed, light 1 off to the
// side is visible, with the terms of the equation computed here.
TEST(RaytraceExplain, ShadowedAndLitTermsAreTheEquations) {
  const std::string scene = scratch("shadow.scene");
  write_whole_file(scene, camera("0 2 4", "0 0 0") +
                              "ambient 0.2 0.3 0.4\n"
                              "light 0 5 0  1 1 1\n"
                              "light 4 3 0  0.5 0.6 0.7\n"
                              "material floor ka 0.5 0.5 0.5 kd 0.8 0.4 0.2 ks 0.5 0.25 1 shininess 3\n"
                              "material ball kd 1 1 1\n"
                              "plane 0 1 0 0 floor\n"
                              "sphere 0 1 0 0.5 ball\n");
  const Json json = explain(scene, 2, 2);
  const Json& ray = json["ray"];
  expect_near(vec(ray["origin"]), {0, 2, 4}, 0, "eye");
  const Json& hit = ray["hit"];
  EXPECT_EQ(hit["id"].number, 1);
  expect_near(vec(hit["point"]), {0, 0, 0}, 1e-12, "the floor below the sphere");
  expect_near(vec(hit["normal"]), {0, 1, 0}, 1e-15, "floor normal");
  expect_near(vec(ray["ambient"]), {0.1, 0.15, 0.2}, 1e-15, "ka·Ia");
  const Json& above = ray["lights"][0];
  EXPECT_FALSE(above["visible"].boolean) << "the sphere lies between the point and light 0";
  const Json& side = ray["lights"][1];
  EXPECT_TRUE(side["visible"].boolean);
  // L = (0.8, 0.6, 0), N·L = 0.6; R = 2(N·L)N − L = (−0.8, 0.6, 0); V = (0, 2, 4)/√20.
  const V3 intensity{0.5, 0.6, 0.7};
  const double n_dot_l = 0.6, r_dot_v = 1.2 / std::sqrt(20.0);
  expect_near(vec(side["diffuse"]), scale(mul(intensity, {0.8, 0.4, 0.2}), n_dot_l), 1e-12, "Il·kd·N·L");
  expect_near(vec(side["specular"]), scale(mul(intensity, {0.5, 0.25, 1}), std::pow(r_dot_v, 3)), 1e-12,
              "Il·ks·(R·V)^n");
  // The shadow rays end at their lights.
  expect_near(add(vec(above["shadow_ray"]["origin"]), vec(above["shadow_ray"]["direction"])), {0, 5, 0}, 1e-12,
              "shadow ray 0");
  const V3 expected = add({0.1, 0.15, 0.2}, add(scale(mul(intensity, {0.8, 0.4, 0.2}), n_dot_l),
                                                scale(mul(intensity, {0.5, 0.25, 1}), std::pow(r_dot_v, 3))));
  expect_near(vec(ray["color"]), expected, 1e-12, "the pixel's color");
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(json["value"][c].number, byte(expected[c]));
  EXPECT_EQ(ray["reflect"].type, Json::Type::Null);
  EXPECT_EQ(ray["transmit"].type, Json::Type::Null);
}

// An eye ray meets a glass sphere (IOR 1.5) at 30° incidence: the refracted ray obeys
// sin θt = sin θi / 1.5 and bends toward the normal, into the sphere.
TEST(RaytraceExplain, RefractionFollowsSnellsLaw) {
  const std::string scene = scratch("snell.scene");
  write_whole_file(scene, camera("0 0.5 5", "0 0.5 0") +
                              "material glass ks 0.5 0.5 0.5 reflect 0.1 transmit 0.8 1.5\n"
                              "sphere 0 0 0 1 glass\n");
  const Json json = explain(scene, 2, 2);
  const Json& ray = json["ray"];
  const V3 n{0, 0.5, std::sqrt(0.75)};
  expect_near(vec(ray["hit"]["point"]), n, 1e-12, "hit");
  expect_near(vec(ray["hit"]["normal"]), n, 1e-12, "normal");
  const Json& transmit = ray["transmit"];
  EXPECT_FALSE(transmit["total_internal_reflection"].boolean);
  expect_near(vec(transmit["weight"]), {0.8, 0.8, 0.8}, 0, "transmit weight");
  const Json& refracted = transmit["ray"];
  EXPECT_EQ(refracted["kind"].string, "refract");
  EXPECT_EQ(refracted["depth"].number, 2);
  const V3 t = unit(vec(refracted["direction"]));
  EXPECT_NEAR(norm(cross(n, t)), 0.5 / 1.5, 1e-12) << "sin θt = sin θi / n";
  EXPECT_LT(dot(t, n), 0) << "into the sphere";
  EXPECT_NEAR(t[0], 0, 1e-15) << "in the plane of incidence";
  // The mirror ray: angle of reflection = angle of incidence.
  const Json& reflect = ray["reflect"];
  expect_near(vec(reflect["weight"]), {0.1, 0.1, 0.1}, 0, "reflect weight");
  const V3 m = unit(vec(reflect["ray"]["direction"]));
  EXPECT_EQ(reflect["ray"]["kind"].string, "reflect");
  expect_near(m, sub({0, 0, -1}, scale(n, 2 * dot({0, 0, -1}, n))), 1e-12, "mirror direction");
  // Inside, the refracted ray leaves the sphere again (it started inside: the normal is flipped).
  const Json& inside = refracted["hit"];
  EXPECT_EQ(inside["id"].number, 1);
  EXPECT_GT(dot(vec(inside["normal"]), vec(inside["point"])) * -1, 0) << "normal faces inward, toward the ray";
}

// A ray inside a glass sphere meets its surface at a grazing angle, sin θ = 0.9 > 1/1.5: total
// internal reflection. The transmitted share follows the mirror ray, at every bounce (each
// meets the surface at the same angle) until depth 5.
TEST(RaytraceExplain, TotalInternalReflectionGoesToTheMirrorRay) {
  const std::string scene = scratch("tir.scene");
  write_whole_file(scene,
                   camera("0 0.9 0", "0 0.9 -1") +
                       "ambient 0.1 0.1 0.1\nlight 0 0 5  1 1 1\n"
                       "material glass ka 0.1 0.2 0.3 ks 0.4 0.4 0.4 shininess 10 reflect 0.05 transmit 0.9 1.5\n"
                       "sphere 0 0 0 1 glass\n");
  const Json json = explain(scene, 2, 2);
  const Json* node = &json["ray"];
  const double cos_i = std::sqrt(1 - 0.81);
  for (int depth = 1; depth <= 5; ++depth) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    const V3 d = unit(vec((*node)["direction"]));
    const V3 normal = vec((*node)["hit"]["normal"]), point = vec((*node)["hit"]["point"]);
    EXPECT_NEAR(norm(point), 1, 1e-9) << "on the sphere";
    expect_near(normal, scale(point, -1 / norm(point)), 1e-9, "inward: the ray is inside");
    // (Each bounce's start is offset off the surface by 2^-32 relative, which adds up slowly.)
    EXPECT_NEAR(-dot(d, normal), cos_i, 1e-8) << "the same grazing angle at every bounce";
    if (depth == 5) {
      EXPECT_EQ((*node)["reflect"].type, Json::Type::Null);
      EXPECT_EQ((*node)["transmit"].type, Json::Type::Null);
      break;
    }
    const Json& transmit = (*node)["transmit"];
    ASSERT_NE(transmit.type, Json::Type::Null);
    EXPECT_TRUE(transmit["total_internal_reflection"].boolean);
    expect_near(vec(transmit["weight"]), {0.9, 0.9, 0.9}, 0, "transmit weight");
    const Json& mirror = transmit["ray"];
    EXPECT_EQ(mirror["kind"].string, "reflect");
    expect_near(unit(vec(mirror["direction"])), sub(d, scale(normal, 2 * dot(d, normal))), 1e-9, "mirror direction");
    // The reflect entry holds the same mirror ray with the material's own weight.
    const Json& reflect = (*node)["reflect"];
    expect_near(vec(reflect["weight"]), {0.05, 0.05, 0.05}, 0, "reflect weight");
    expect_near(vec(reflect["ray"]["direction"]), vec(mirror["direction"]), 0, "one mirror ray");
    expect_near(vec(reflect["ray"]["color"]), vec(mirror["color"]), 0, "one mirror ray");
    node = &mirror;
  }
  check_node(json["ray"], "eye", 1, facts(scene), "tir");
}

TEST(RaytraceExplain, BadArgumentsAreOneLineErrors) {
  const std::string scene = CGLAB_SOURCE_DIR "/scenes/spheres.scene", broken = scratch("broken.scene");
  write_whole_file(broken, "image 4 4\nfrustum -1 1 -1 1 1\nsphere 0 0 -3 1 nothing\n");
  for (const std::string& bad :
       {"raytrace explain '" + scene + "'", "raytrace explain '" + scene + "' --pixel 3",
        "raytrace explain '" + scene + "' --pixel 3,x", "raytrace explain '" + scene + "' --pixel -1,0",
        "raytrace explain '" + scene + "' --pixel 100000,0", "raytrace explain '" + scene + "' --pixel 0,240",
        "raytrace explain '" + scene + "' --pixel 0,0 --spp 0", "raytrace explain '" + broken + "' --pixel 0,0"}) {
    const auto r = run_cglab(bad, scratch("bad"));
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_LT(r.status, 128) << bad;
    EXPECT_EQ(r.err.rfind("cglab: ", 0), 0u) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << bad << ": " << r.err;
  }
  const auto r = run_cglab("raytrace explain '" + broken + "' --pixel 0,0", scratch("bad"));
  EXPECT_NE(r.err.find("broken.scene:3:"), std::string::npos) << r.err;
}

}  // namespace
