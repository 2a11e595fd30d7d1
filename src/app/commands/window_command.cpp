// `cglab` (launcher) and `cglab gui LAB`: the interactive window; without a display, the launcher
// says so and renders a gallery of every lab headlessly instead.
#include <cstdio>

#include "app/args.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "app/window_settings.h"
#include "app/window_shell.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "gl/window.h"

namespace cglab {

namespace {

void add_window_options(ArgParser& parser) {
  parser.option("--size", "WxH", "initial window size (default: the size it had when last closed, first 1280x720)")
      .option("--record", "FILE", "record every input action and parameter change to FILE, as they happen")
      .option("--frames", "N", "close after N frames (for scripted runs and tests)")
      .option("--screenshot", "FILE", "with --frames: save the last frame to FILE")
      .option("--inspect", "FILE", "when the window closes, write the open lab's state as JSON (what the dumps print)")
      .flag("--show-about", "open with the F1 help shown on the lab's \"About this assignment\" tab")
      .flag("--fixed-step",
            "advance the lab 1/60 s a frame and do its work offline, as `cglab shot` does (not by the wall clock), "
            "so that a recording replays exactly");
}

ShellOptions shell_options(const ArgParser& parser) {
  ShellOptions options;
  std::tie(options.width, options.height) = parser.get_size("--size", {1280, 720}, 64, kMaxWindowSide);
  options.size_given = parser.has("--size");
  check_memory(memory_product(static_cast<std::uint64_t>(options.width) * static_cast<std::uint64_t>(options.height),
                              kFrameBytesPerPixel),
               "a " + std::to_string(options.width) + "x" + std::to_string(options.height) + " window");
  options.record_path = parser.get("--record");
  options.max_frames = parser.get_int("--frames", 0, 1, 100000000);
  options.screenshot_path = parser.get("--screenshot");
  options.inspect_path = parser.get("--inspect");
  options.fixed_step = parser.has("--fixed-step");
  options.show_about = parser.has("--show-about");
  // Checked now, not when the window closes after the session they are meant to keep.
  if (!options.record_path.empty()) check_output_path(options.record_path);
  if (!options.screenshot_path.empty()) check_output_path(options.screenshot_path);
  if (!options.inspect_path.empty()) check_output_path(options.inspect_path);
  return options;
}

}  // namespace

int run_launch_command(std::span<const std::string> args) {
  ArgParser parser(
      "launch", "[launch] [--size WxH] [--gallery DIR]",
      "Open the launcher window listing every lab. With no display, render a gallery of every lab to PNG files.");
  add_window_options(parser);
  parser.option("--gallery", "DIR", "where the no-display gallery goes (default gallery/)");
  add_scene_option(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  check_record_path(parser, {parser.get("--screenshot"), parser.get("--inspect")}, {});
  if (!gl::Window::display_available()) {
    const std::string dir = parser.get("--gallery", "gallery");
    std::printf(
        "cglab: no display (DISPLAY and WAYLAND_DISPLAY are unset), so no window can open.\n"
        "Rendering every lab headlessly instead, into %s/:\n",
        dir.c_str());
    for (const auto& path : render_gallery(dir, 1280, 720)) std::printf("  %s\n", path.c_str());
    std::printf("Open them with any image viewer; run 'cglab shot LAB -o FILE.png --input \"...\"' for more.\n");
    return 0;
  }
  return run_window_shell(shell_options(parser));
}

int run_gui_command(std::span<const std::string> args) {
  ArgParser parser("gui", "gui LAB [--set KEY=VALUE] [--input \"ACTION ...\"] [--replay FILE] [--record FILE]",
                   "Open one lab in a window (Esc returns to the launcher).");
  parser.positional("LAB", lab_names_in_words());
  add_lab_options(parser);
  add_student_option(parser);
  add_window_options(parser);
  if (!parser.parse(args)) return 0;
  apply_scene_option(parser);
  ShellOptions options = shell_options(parser);
  options.initial_lab = *parser.positional_value("LAB");
  if (parser.has("--student")) options.initial_context = app_lab_context(parser, options.initial_lab);
  // The lab's controls alone (its model: no GL yet, made as the window will make it: a replay may
  // set the student's view) check it all before any window.
  const auto model = create_lab_model(options.initial_lab, options.initial_context.value_or(app_lab_context()));
  options.set = parser.all("--set");
  options.input = parser.all("--input");
  options.replay = read_validated_replay(parser, model->controls(), options.max_frames > 0 ? options.max_frames : -1);
  options.replay_path = parser.get("--replay");
  check_record_path(parser, {options.screenshot_path, options.inspect_path}, options.replay);
  if (!gl::Window::display_available())
    throw Error("no display (DISPLAY is unset): use 'cglab shot " + options.initial_lab +
                " -o FILE.png' to render headlessly");
  return run_window_shell(options);
}

}  // namespace cglab
