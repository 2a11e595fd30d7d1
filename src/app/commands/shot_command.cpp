// `cglab shot LAB -o OUT.png [--size WxH] [--input "..."] [--frames N] [--panel]` — renders a lab headlessly
// exactly as its window draws it (docs/reference.md).
#include <cstdio>
#include <optional>

#include "app/args.h"
#include "app/lab_frames.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/image.h"
#include "core/output_file.h"
#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab {

int run_shot_command(std::span<const std::string> args) {
  ArgParser parser("shot", "shot LAB -o OUT.png [--size WxH] [--input \"ACTION ...\"] [--frames N]",
                   "Render LAB headlessly (EGL, no display) after applying inputs, and write a PNG.");
  parser.positional("LAB", lab_names_in_words())
      .option("-o", "OUT.png", "output PNG (written atomically)")
      .option("--size", "WxH", "framebuffer size (default 1280x720)")
      .option("--frames", "N", "animation frames to run at 1/60 s each (default 1)")
      .flag("--panel",
            "draw the lab's panel docked at the right, as the window does (the view gets the rest); replayed panel "
            "clicks act")
      .option("--record", "FILE", "record the changes the run makes (those of replayed panel clicks included)")
      .option("--panel-items", "FILE",
              "with --panel: write where the last frame's panel drew each button and checkbox, 'ID X,Y' a line (for "
              "scripted clicks)");
  add_lab_options(parser);
  add_student_option(parser);
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  const std::string lab_name = *parser.positional_value("LAB");
  const auto lab = create_lab(lab_name, app_lab_context(parser, lab_name));
  if (print_lab_lists(parser, *lab)) return 0;
  if (!parser.has("-o")) parser.fail("missing -o OUT.png");
  OutputFiles outputs;
  const OutputFiles::Id png = outputs.add(parser.get("-o"));
  const auto size = parser.get_size("--size", {1280, 720}, 2, 8192);
  const int width = size.first, height = size.second;  // plain variables: lambdas capture them (clang 14)
  const int frames = parser.get_int("--frames", 1, 1, 1000000);

  std::optional<ReplayRecorder> recorder;
  if (parser.has("--record")) recorder.emplace(parser.get("--record"));
  if (parser.has("--panel-items") && !parser.has("--panel")) parser.fail("--panel-items needs --panel");
  const bool list_items = parser.has("--panel-items");
  const OutputFiles::Id items_file = list_items ? outputs.add(parser.get("--panel-items")) : OutputFiles::Id{};
  std::vector<PanelItem> items;

  gl::HeadlessContext context(width, height);
  lab->setup();
  lab->set_offline(true);
  HeadlessRun run;
  run.width = width, run.height = height, run.frames = frames, run.panel = parser.has("--panel"),
  run.title = find_lab(lab_name)->title;
  LabFrames lab_frames(*lab, apply_lab_options(parser, *lab, frames), parser.get("--replay"), run.panel);
  if (recorder) lab_frames.record_to(&*recorder, nullptr);
  if (list_items) run.items = &items;
  run_headless_frames(run, lab_frames);
  const Image image = gl::read_pixels(width, height);
  lab->teardown();
  outputs.stage(png, encode_png(image));
  if (list_items) {
    std::string listing =
        "# cglab shot --panel-items: ID X,Y (the centre of each button and checkbox, panel coordinates)\n";
    char position[64];
    for (const PanelItem& item : items) {
      std::snprintf(position, sizeof position, " %.1f,%.1f\n", static_cast<double>(item.x),
                    static_cast<double>(item.y));
      listing += item.id + position;
    }
    outputs.stage(items_file, listing);
  }
  outputs.commit();
  report_written(parser, list_items ? std::vector<std::string>{parser.get("-o"), parser.get("--panel-items")}
                                    : std::vector<std::string>{parser.get("-o")});
  return 0;
}

}  // namespace cglab
