// `cglab raytrace ray SCENE --origin X,Y,Z --direction X,Y,Z [--json]` (docs/raytrace-scenes.md,
// "A ray you supply"; Assignment 4 Part I, item 1): casts the one ray the user gives and prints,
// for every object, the discriminant, the roots and whether it is hit, and the closest hit with
// its point and normal (raytrace/user_ray.h).
#include <cmath>
#include <cstdio>
#include <string>

#include "app/args.h"
#include "core/json.h"
#include "core/text_input.h"
#include "raytrace/scene_parser.h"
#include "raytrace/user_ray.h"

namespace cglab {

namespace {

Vec3d vector_option(ArgParser& parser, const std::string& name) {
  if (!parser.has(name)) parser.fail("missing " + name + " X,Y,Z");
  const std::string text = parser.get(name);
  const auto fields = split_tokens(text, ',');
  Vec3d v;
  bool ok = fields.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const auto x = parse_double(fields[i]);
    ok = x && std::isfinite(*x);
    if (ok) (i == 0 ? v.x : i == 1 ? v.y : v.z) = *x;
  }
  if (!ok) parser.fail(name + " expects three comma-separated finite numbers X,Y,Z, found '" + text + "'");
  return v;
}

}  // namespace

int run_raytrace_ray_command(std::span<const std::string> args) {
  ArgParser parser("raytrace ray", "raytrace ray SCENE --origin X,Y,Z --direction X,Y,Z [--json]",
                   "Cast one ray p(t) = o + t d into a scene and show, for every object, the discriminant\n"
                   "B^2 - 4AC of its equation along the ray (quadrics: spheres, cones), its real roots t in\n"
                   "units of d, whether it is hit (a root > 0), and the closest hit with its point and normal.");
  parser.positional("SCENE", "scene file, or .nff (Standard Procedural Databases)")
      .option("--origin", "X,Y,Z", "the ray's origin o")
      .option("--direction", "X,Y,Z", "the ray's direction d (not normalised: roots are in units of it)")
      .flag("--json", "print one JSON object instead of text");
  if (!parser.parse(args)) return 0;
  const Vec3d origin = vector_option(parser, "--origin"), direction = vector_option(parser, "--direction");
  if (direction.x == 0 && direction.y == 0 && direction.z == 0) parser.fail("--direction must not be zero");
  const raytrace::Scene scene = raytrace::load_scene(*parser.positional_value("SCENE"));
  for (const auto& w : scene.warnings) std::fprintf(stderr, "cglab: warning: %s\n", w.c_str());
  const raytrace::UserRay ray = raytrace::cast_user_ray(scene, origin, direction);
  if (parser.has("--json")) {
    JsonWriter json;
    raytrace::write_json(json, ray);
    std::printf("%s\n", json.str().c_str());
  } else {
    std::fputs(raytrace::describe(ray).c_str(), stdout);
  }
  return 0;
}

}  // namespace cglab
