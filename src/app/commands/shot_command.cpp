// `cglab shot LAB -o OUT.png [--size WxH] [--input "..."] [--frames N] [--panel]` — renders a lab headlessly
// exactly as its window draws it (CONTRACTS.md).
#include <cstdio>
#include <optional>

#include "app/args.h"
#include "app/docked_panel.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/output_file.h"
#include "core/image.h"
#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab {


int run_shot_command(std::span<const std::string> args) {
  ArgParser parser("shot", "shot LAB -o OUT.png [--size WxH] [--input \"ACTION ...\"] [--frames N]",
                   "Render LAB headlessly (EGL, no display) after applying inputs, and write a PNG.");
  parser.positional("LAB", "raster, rotations, flight, raytrace or particles")
      .option("-o", "OUT.png", "output PNG (written atomically)")
      .option("--size", "WxH", "framebuffer size (default 1280x720)")
      .option("--frames", "N", "animation frames to run at 1/60 s each (default 1)")
      .flag("--panel", "draw the lab's panel docked at the right, as the window does (the view gets the rest)");
  add_lab_options(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  const std::string lab_name = *parser.positional_value("LAB");
  const auto lab = create_lab(lab_name);
  if (print_lab_lists(parser, *lab)) return 0;
  if (!parser.has("-o")) parser.fail("missing -o OUT.png");
  OutputFiles outputs;
  const OutputFiles::Id png = outputs.add(parser.get("-o"));
  const auto size = parser.get_size("--size", {1280, 720}, 2, 8192);
  const int width = size.first, height = size.second;  // plain variables: lambdas capture them (clang 14)
  const int frames = parser.get_int("--frames", 1, 1, 1000000);

  gl::HeadlessContext context(width, height);
  const DockLayout layout = dock_layout(width, height, parser.has("--panel"));
  std::optional<HeadlessImGui> imgui;
  if (parser.has("--panel")) imgui.emplace();
  lab->setup();
  lab->set_offline(true);
  const auto replay = apply_lab_options(parser, *lab, frames);
  render_offline_frames(*lab, frames, layout.view_width, layout.view_height, replay, parser.get("--replay"));
  if (imgui) {
    std::string message;
    imgui->render(width, height, [&] { draw_docked_panel(*lab, find_lab(lab_name)->title, width, height, layout.panel_width, &message); });
  }
  glFinish();
  const Image image = gl::read_pixels(width, height);
  lab->teardown();
  outputs.stage(png, encode_png(image));
  outputs.commit();
  return 0;
}

}  // namespace cglab
