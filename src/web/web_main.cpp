// The page's entry point (docs/reference.md, "Browser build"). index.html turns its URL
// `?lab=LAB&size=WxH&frames=N&set=K=V,...&input=A+B&shot=1` into these arguments:
//   [LAB] [--size WxH] [--frames N] [--set K=V]... [--input "A B"]... [--shot]
// With --frames or --shot the page renders what `cglab shot LAB --size WxH --frames N` renders
// (the same frames through app/lab_host.h's run_headless_frames, as `cglab shot`) and stops; otherwise it opens
// the interactive page (web_shell.h) on that lab or on the launcher.
#include <emscripten.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/error.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "web/web_shell.h"

namespace {

// The body is JavaScript: clang-format would split its === and !==.
// clang-format off
EM_JS(void, page_done, (int ok, const char* text), {
  if (typeof Module.cglabDone === 'function') Module.cglabDone(ok !== 0, UTF8ToString(text));
});
// clang-format on

void render_shot(const cglab::ArgParser& parser) {
  const auto [width, height] = parser.get_size("--size", {1280, 720}, 2, 8192);
  const int frames = parser.get_int("--frames", 1, 1, 1000000);
  const std::string lab_name = parser.positional_value("LAB").value_or("");
  cglab::registered_lab(lab_name);                           // an unknown lab fails before the canvas is made
  static cglab::gl::HeadlessContext surface(width, height);  // the canvas keeps the picture
  cglab::LabHost host(lab_name, false);
  host.set_offline(true);
  host.play(cglab::apply_lab_options(parser, host.controls(), frames), parser.get("--replay"));
  cglab::HeadlessRun run;
  run.width = width, run.height = height, run.frames = frames;
  cglab::run_headless_frames(run, host);
}

int run(const std::vector<std::string>& args) {
  cglab::ArgParser parser("index.html", "index.html?lab=LAB&size=WxH&frames=N&set=K=V,...&input=A+B&shot=1",
                          "cglab in the browser: the launcher, a lab, or one lab's shot.");
  parser.positional("LAB", cglab::lab_names_in_words(), false)
      .option("--size", "WxH", "canvas size (default 1280x720)")
      .option("--frames", "N", "render N frames at 1/60 s each, as `cglab shot` does, and stop")
      .flag("--shot", "render like `cglab shot` (1 frame unless --frames) and show only the canvas");
  cglab::add_lab_options(parser);
  parser.parse(args);
  if (parser.has("--shot") || parser.has("--frames")) {
    render_shot(parser);
    return 0;
  }
  cglab::web::PageOptions options;
  options.lab = parser.positional_value("LAB").value_or("");
  options.set = parser.all("--set");
  options.input = parser.all("--input");
  std::tie(options.width, options.height) = parser.get_size("--size", {1280, 720}, 2, 8192);
  cglab::web::start_web_shell(options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    run(std::vector<std::string>(argv + 1, argv + argc));
    page_done(1, "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: %s\n", e.what());
    page_done(0, e.what());
  }
  return 0;
}
