// `cglab raytrace render SCENE -o OUT.png [--ids IDS.png] [--threads N] [--spp N] [--stats] [--spd]`
// (docs/reference.md, "Ray casting"): renders a scene file or an NFF scene, with its progress on
// stderr past 2 s (core/progress.h) and the ray statistics as JSON on stderr's last line.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "app/args.h"
#include "core/image.h"
#include "core/json.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/progress.h"
#include "raytrace/accelerator.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_parser.h"

namespace cglab {

namespace {

using namespace raytrace;

Image to_image(const Frame& frame) {
  Image image(frame.width, frame.height, 3);
  for (int j = 0; j < frame.height; ++j)
    for (int i = 0; i < frame.width; ++i) {
      const Vec3d c = frame.color(i, j);
      std::uint8_t* p = image.at(i, frame.height - 1 - j);  // PNG row 0 is the top row, j = H − 1
      p[0] = to_byte(c.x), p[1] = to_byte(c.y), p[2] = to_byte(c.z);
    }
  return image;
}

int render_command(std::span<const std::string> args) {
  ArgParser parser("raytrace render",
                   "raytrace render SCENE -o OUT.png [--ids IDS.png] [--threads N] [--spp N] [--stats] [--spd]",
                   "Ray trace a scene file (docs/raytrace-scenes.md) or an NFF scene (.nff) into a PNG.");
  parser
      .positional("SCENE",
                  "scene file, or .nff (Standard Procedural Databases); - reads a scene file from standard input")
      .option("-o", "OUT.png", "output image (written atomically; folder checked first)")
      .option("--ids", "IDS.png",
              "also write object ids as a 16-bit grayscale PNG (0 = background); both files or neither are written")
      .option("--threads", "N", "worker threads (default: all cores)")
      .option("--spp", "N", "stratified eye rays per pixel (default 1: the pixel center)")
      .flag("--stats", "print ray statistics as one JSON object on stderr (its last line)")
      .flag("--spd", "SPD testing procedure: corner rays averaged into pixels, depth 5 (SPD-Readme.txt)");
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  if (!parser.has("-o")) parser.fail("missing -o OUT.png");
  RenderOptions options;
  options.threads = parser.get_int("--threads", 0, 1, 1024);
  options.spp = parser.get_int("--spp", 1, 1, 65536);
  options.spd = parser.has("--spd");
  options.ids = parser.has("--ids");  // the frame keeps the ids only for --ids
  if (options.spd && parser.has("--spp"))
    parser.fail("--spd fixes the sampling (corner rays); it cannot be combined with --spp");
  // Both outputs are checked before the scene is read, and written as one set: both or neither.
  OutputFiles outputs;
  const OutputFiles::Id color_png = outputs.add(parser.get("-o"));
  const OutputFiles::Id ids_png = parser.has("--ids") ? outputs.add(parser.get("--ids")) : color_png;

  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = load_scene(*parser.positional_value("SCENE"), InputFile::Stdin::allowed);
  {
    const int w = scene.camera.width + (options.spd ? 1 : 0), h = scene.camera.height + (options.spd ? 1 : 0);
    check_memory(memory_product(memory_product(static_cast<std::uint64_t>(w), static_cast<std::uint64_t>(h)),
                                kRenderBytesPerPixel * (options.spd ? 2 : 1)),
                 "a " + std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height) + " render of " +
                     scene.source);
  }
  for (const auto& w : scene.warnings) std::fprintf(stderr, "cglab: warning: %s\n", w.c_str());
  if (parser.has("--ids") && scene.object_count > 65535)
    throw Error("--ids holds at most 65535 objects; " + scene.source + " has " + std::to_string(scene.object_count));
  const Accelerator accel(scene);
  const double preprocess = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::optional<Progress> progress;  // docs/hardening.md "Long jobs say how far they are"
  const RenderResult result = render(scene, accel, options, [&progress](int done, int total) {
    if (!progress) progress.emplace("raytrace render", "tiles", static_cast<std::uint64_t>(total));
    progress->update(static_cast<std::uint64_t>(done));
  });
  progress.reset();

  outputs.stage(color_png, encode_png(to_image(result.frame)));
  if (parser.has("--ids")) {
    const Frame& f = result.frame;
    std::vector<std::uint16_t> ids(static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height));
    for (int j = 0; j < f.height; ++j)
      for (int i = 0; i < f.width; ++i)
        ids[static_cast<std::size_t>(f.height - 1 - j) * static_cast<std::size_t>(f.width) +
            static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(f.ids[f.index(i, j)]);
    outputs.stage(ids_png, encode_png_gray16(f.width, f.height, ids));
  }
  outputs.commit();
  report_written(parser, parser.has("--ids") ? std::vector<std::string>{parser.get("-o"), parser.get("--ids")}
                                             : std::vector<std::string>{parser.get("-o")});
  if (parser.has("--stats")) {
    const RayStats& s = result.stats;
    JsonWriter json;
    json.begin_object()
        .key("eye_rays")
        .value(static_cast<long long>(s.eye_rays))
        .key("eye_hits")
        .value(static_cast<long long>(s.eye_hits))
        .key("reflect_rays")
        .value(static_cast<long long>(s.reflect_rays))
        .key("refract_rays")
        .value(static_cast<long long>(s.refract_rays))
        .key("shadow_rays")
        .value(static_cast<long long>(s.shadow_rays))
        .key("rays")
        .value(static_cast<long long>(s.total()))
        .key("preprocess_seconds")
        .value(preprocess)
        .key("trace_seconds")
        .value(result.trace_seconds)
        .key("threads")
        .value(result.threads)
        .key("width")
        .value(result.frame.width)
        .key("height")
        .value(result.frame.height)
        .key("spp")
        .value(options.spd ? 1 : options.spp)
        .key("spd")
        .value(options.spd)
        .key("objects")
        .value(static_cast<long long>(scene.object_count))
        .key("primitives")
        .value(accel.primitive_count())
        .key("bvh_nodes")
        .value(accel.bvh().nodes.size())
        .key("bvh_depth")
        .value(accel.bvh().depth)
        .key("mrays_per_second")
        .value(result.trace_seconds > 0 ? static_cast<double>(s.total()) / result.trace_seconds / 1e6 : 0.0)
        .end_object();
    std::fprintf(stderr, "%s\n", json.str().c_str());
  }
  return 0;
}

}  // namespace

int run_raytrace_explain_command(std::span<const std::string> args);  // raytrace_explain_command.cpp
int run_raytrace_ray_command(std::span<const std::string> args);      // raytrace_ray_command.cpp

int run_raytrace_command(std::span<const std::string> args) {
  if (!args.empty() && args[0] == "render") return render_command(args.subspan(1));
  if (!args.empty() && args[0] == "explain") return run_raytrace_explain_command(args.subspan(1));
  if (!args.empty() && args[0] == "ray") return run_raytrace_ray_command(args.subspan(1));
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::printf(
        "usage: cglab raytrace render SCENE -o OUT.png [--ids IDS.png] [--threads N] [--spp N] [--stats] [--spd]\n"
        "  render   ray trace a scene file or NFF scene (see cglab raytrace render --help)\n"
        "  explain  one pixel's ray tree and illumination terms as JSON (cglab raytrace explain --help)\n"
        "  ray      one ray you give: each object's discriminant, roots and hit (cglab raytrace ray --help)\n");
    return args.empty() ? 2 : 0;
  }
  throw UsageError("unknown raytrace subcommand " + quote_token(args[0]) + " (expected: render, explain or ray)");
}

}  // namespace cglab
