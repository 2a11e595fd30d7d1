// The page's entry point (docs/reference.md, "Browser build"). index.html turns its URL
// `?lab=LAB&size=WxH&frames=N&set=K=V,...&input=A+B&shot=1` into these arguments:
//   [LAB] [--size WxH] [--frames N] [--set K=V]... [--input "A B"]... [--shot]
// With --frames or --shot the page renders what `cglab shot LAB --size WxH --frames N` renders
// (the same frames through app/lab_host.h's run_headless_frames, as `cglab shot`) and stops; otherwise it opens
// the interactive page (web_shell.h) on that lab or on the launcher.
// `?bench=WORKLOAD[&json=1][&only=S][&quick=1]` (--bench WORKLOAD …) prints the rows `cglab bench WORKLOAD`
// prints, from the same workload code (bench/); `?selftest=gl` runs the legacy-GL shim's checks
// (gl_self_test.h). Both print to the page and stop.
#include <emscripten.h>
#include <sys/stat.h>

#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/error.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "web/gl_self_test.h"
#include "web/web_shell.h"

namespace cglab {
int run_bench_command(std::span<const std::string> args);  // bench/bench_command.cpp
}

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
      .flag("--shot", "render like `cglab shot` (1 frame unless --frames) and show only the canvas")
      .option("--bench", "WORKLOAD", "print the rows of `cglab bench WORKLOAD` (raster, raytrace, particles, flight)")
      .flag("--json", "with --bench: as `cglab bench --json`")
      .option("--only", "SUBSTRING", "with --bench: as `cglab bench --only`")
      .flag("--quick", "with --bench: as `cglab bench --quick`")
      .option("--selftest", "gl", "run the legacy-GL shim's checks and print them");
  cglab::add_lab_options(parser);
  parser.parse(args);
  if (parser.has("--bench")) {
    std::vector<std::string> bench{parser.get("--bench")};
    if (parser.has("--json")) bench.push_back("--json");
    if (parser.has("--quick")) bench.push_back("--quick");
    if (parser.has("--only")) bench.insert(bench.end(), {"--only", parser.get("--only")});
    std::fflush(stdout);
    cglab::run_bench_command(bench);
    std::fflush(stdout);
    return 0;
  }
  if (parser.has("--selftest")) {
    if (parser.get("--selftest") != "gl") parser.fail("--selftest: only \"gl\" is known");
    const int failed = cglab::web::run_gl_self_test();
    std::fflush(stdout);
    if (failed) throw cglab::Error(std::to_string(failed) + " legacy-GL checks failed");
    return 0;
  }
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
  // Emscripten's umask starts at 0777, which makes every file written here (a Save As…, through
  // core/output_file.h) mode 0 and so unreadable for its download: a desktop's usual 022 instead.
  ::umask(022);
  try {
    run(std::vector<std::string>(argv + 1, argv + argc));
    page_done(1, "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cglab: %s\n", e.what());
    page_done(0, e.what());
  }
  return 0;
}
