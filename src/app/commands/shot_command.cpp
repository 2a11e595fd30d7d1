// `cglab shot LAB -o OUT.png [--size WxH] [--input "..."] [--frames N] [--panel]` — renders a lab headlessly
// exactly as its window draws it (docs/reference.md).
#include <cstdio>
#include <optional>

#include "app/args.h"
#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/image.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "video/video_encoder.h"

namespace cglab {

int run_shot_command(std::span<const std::string> args) {
  ArgParser parser("shot", "shot LAB -o OUT.png [--size WxH] [--input \"ACTION ...\"] [--frames N]",
                   "Render LAB headlessly (EGL, no display) after applying inputs, and write a PNG.");
  parser.positional("LAB", lab_names_in_words())
      .option("-o", "OUT.png", "output PNG (written atomically)")
      .option("--size", "WxH", "framebuffer size (default 1280x720)")
      .option("--frames", "N",
              "animation frames to run at 1/60 s each (default 1; with --replay, through the recording's last frame)")
      .flag("--panel",
            "draw the lab's panel docked at the right, as the window does (the view gets the rest); replayed panel "
            "clicks act")
      .option("--video", "OUT.mp4|OUT.gif",
              "also write every rendered frame as a video (H.264 MP4 or GIF, encoded by ffmpeg); -o is then optional")
      .option("--fps", "F", "with --video: frames per second, each frame advancing the lab 1/F s (default 60)")
      .option("--record", "FILE", "record the changes the run makes (those of replayed panel clicks included)")
      .option("--inspect", "FILE", "also write the lab's state after the last frame as JSON (what the dumps print)")
      .option("--panel-items", "FILE",
              "with --panel: write where the last frame's panel drew each button and checkbox, 'ID X,Y' a line (for "
              "scripted clicks)");
  add_lab_options(parser);
  add_student_option(parser);
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  const std::string lab_name = *parser.positional_value("LAB");
  const LabContext context = app_lab_context(parser, lab_name);  // with --student's library
  {
    // The lab's controls alone (its model, no GL) answer the lists and check the replay, before
    // any surface is made.
    const auto model = create_lab_model(lab_name, context);
    if (print_lab_lists(parser, model->controls())) return 0;
  }
  const bool video = parser.has("--video");
  if (!parser.has("-o") && !video) parser.fail("missing -o OUT.png (or --video OUT.mp4)");
  if (parser.has("--fps") && !video) parser.fail("--fps needs --video");
  const int fps = parser.get_int("--fps", 60, 1, 240);
  OutputFiles outputs;
  const bool png_wanted = parser.has("-o");
  const OutputFiles::Id png = png_wanted ? outputs.add(parser.get("-o")) : OutputFiles::Id{};
  const OutputFiles::Id video_file = video ? outputs.add(parser.get("--video")) : OutputFiles::Id{};
  const VideoFormat video_format = video ? video_format_of(parser.get("--video")) : VideoFormat::mp4;
  const auto size = parser.get_size("--size", {1280, 720}, 2, 8192);
  const int width = size.first, height = size.second;  // plain variables: lambdas capture them (clang 14)
  const long long given_frames = parser.has("--frames") ? parser.get_int("--frames", 1, 1, 1000000) : -1;
  std::vector<ReplayEvent> replay =
      read_validated_replay(parser, create_lab_model(lab_name, context)->controls(), given_frames);
  // Without --frames: one frame, or a replay's frames through its last (its end line).
  const long long frames = given_frames > 0 ? given_frames : parser.has("--replay") ? replay_last_frame(replay) + 1 : 1;
  check_memory(
      memory_product(static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height), kFrameBytesPerPixel),
      "a " + std::to_string(width) + "x" + std::to_string(height) + " shot");

  if (parser.has("--panel-items") && !parser.has("--panel")) parser.fail("--panel-items needs --panel");
  const bool list_items = parser.has("--panel-items");
  const OutputFiles::Id items_file = list_items ? outputs.add(parser.get("--panel-items")) : OutputFiles::Id{};
  const bool inspect = parser.has("--inspect");
  const OutputFiles::Id inspect_file = inspect ? outputs.add(parser.get("--inspect")) : OutputFiles::Id{};
  check_record_path(
      parser, {parser.get("-o"), parser.get("--panel-items"), parser.get("--inspect"), parser.get("--video")}, replay);
  std::optional<ReplayRecorder> recorder;
  if (parser.has("--record")) recorder.emplace(parser.get("--record"));
  std::vector<PanelItem> items;

  gl::HeadlessContext surface(width, height);
  HeadlessRun run;
  run.width = width, run.height = height, run.frames = frames, run.panel = parser.has("--panel");
  LabHost host(lab_name, run.panel, &context);
  host.set_offline(true);
  apply_set_and_input(parser, host.controls());
  host.play(std::move(replay), parser.get("--replay"));
  if (recorder) host.record_to(&*recorder, nullptr);
  if (list_items) run.items = &items;
  std::optional<VideoEncoder> encoder;
  if (video) {
    encoder.emplace(video_format, width, height, fps);
    run.step_seconds = 1.0 / fps;
    run.after_frame = [&](long long) { encoder->add_frame(gl::read_pixels(width, height)); };
  }
  run_headless_frames(run, host);
  const Image image = gl::read_pixels(width, height);
  if (inspect) outputs.stage(inspect_file, host.inspect_json());
  if (recorder) recorder->finish(frames - 1);
  if (png_wanted) outputs.stage(png, encode_png(image));
  if (video) outputs.stage(video_file, encoder->finish());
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
  std::vector<std::string> written;
  if (png_wanted) written.push_back(parser.get("-o"));
  if (video) written.push_back(parser.get("--video"));
  if (list_items) written.push_back(parser.get("--panel-items"));
  if (inspect) written.push_back(parser.get("--inspect"));
  report_written(parser, written);
  return 0;
}

}  // namespace cglab
