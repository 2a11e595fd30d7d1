// `cglab raytrace explain SCENE --pixel I,J [--spp N]` (docs/reference.md, "Ray casting"):
// the ray tree of one pixel with every term of the illumination equation, as JSON on
// stdout, recorded by the tracer that renders it (raytrace/ray_explanation.h).
#include <cstdio>
#include <string>

#include "app/args.h"
#include "core/image.h"
#include "core/json.h"
#include "core/text_input.h"
#include "raytrace/accelerator.h"
#include "raytrace/ray_explanation.h"
#include "raytrace/scene_parser.h"

namespace cglab {

int run_raytrace_explain_command(std::span<const std::string> args) {
  ArgParser parser("raytrace explain", "raytrace explain SCENE --pixel I,J [--spp N]",
                   "Explain one pixel of `raytrace render`: its eye ray's tree (reflected and refracted rays,\n"
                   "hits, shadow rays) with ambient, each light's diffuse and specular (0 where shadowed), the\n"
                   "reflect/transmit weights and their rays' colors, as JSON. I from the left, J from the bottom.\n"
                   "The value equals `raytrace render` with the same --spp (without --spd).");
  parser.positional("SCENE", "scene file, or .nff (Standard Procedural Databases)")
      .option("--pixel", "I,J", "the pixel: I from the left, J from the bottom")
      .option("--spp", "N", "eye rays per pixel as in render (default 1: the pixel center)");
  if (!parser.parse(args)) return 0;
  if (!parser.has("--pixel")) parser.fail("missing --pixel I,J");
  const int spp = parser.get_int("--spp", 1, 1, 65536);
  const std::string pixel = parser.get("--pixel");
  const auto fields = split_tokens(pixel, ',');
  const auto i = fields.size() == 2 ? parse_integer(fields[0], 0, kMaxImageSide) : std::nullopt;
  const auto j = fields.size() == 2 ? parse_integer(fields[1], 0, kMaxImageSide) : std::nullopt;
  if (!i || !j)
    parser.fail("--pixel expects two comma-separated integers I,J (0 or more), found " + quote_token(pixel));

  const raytrace::Scene scene = raytrace::load_scene(*parser.positional_value("SCENE"));
  for (const auto& w : scene.warnings) std::fprintf(stderr, "cglab: warning: %s\n", w.c_str());
  const raytrace::Accelerator accel(scene);
  const raytrace::PixelExplanation explanation = raytrace::explain_pixel(scene, accel, int(*i), int(*j), spp);
  JsonWriter json;
  raytrace::write_json(json, explanation);
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace cglab
