// cglab's entry point: dispatches to a subcommand (app/commands/) or, with no arguments, opens the
// launcher window. Errors become one line on stderr: usage errors exit 2, bad input exits 1, and so
// does a failed write to stdout, found when stdout is flushed and closed after the command.
//
// Credits (app/credits.h; `cglab --version` prints them):
// - GLFW 3.3 (zlib license): the window, OpenGL context and input of the labs
// - Dear ImGui 1.86 by Omar Cornut (MIT): the labs' panels and the launcher
// - stb_image and stb_image_write by Sean Barrett (public domain / MIT): PNG reading and writing
// - Mesa 3D (MIT), at run time: OpenGL through llvmpipe and EGL's surfaceless platform (headless shots)
// - GoogleTest (BSD-3-Clause), development only: the tests
// - Google Benchmark (Apache-2.0), development only: bench/math_bench (cglab bench times its own workloads)
// - Embree 3 by Intel (Apache-2.0), only as a peer measured by cglab bench raytrace when installed
// - Standard Procedural Databases by Eric Haines (CC0 / MIT): the SPD scenes and the generators of src/spd
// - Utah teapot by Martin Newell (1975, public domain), bottom patches by Frank Crow: src/spd/teapot_patches.h
// - Textures: none from outside; assets/textures/make_textures.py draws them
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/commands.h"
#include "app/credits.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/standard_output.h"
#include "core/suggest.h"

namespace {

void print_help() {
  std::printf(
      "cglab %s — a computer-graphics lab in one program\n\n"
      "usage: cglab [SUBCOMMAND] [OPTIONS]\n"
      "       cglab              open the launcher window (all labs); without a display, render a gallery\n\n"
      "subcommands:\n",
      CGLAB_VERSION);
  for (const auto& c : cglab::commands()) std::printf("  %-12s %s\n", c.name, c.summary);
  std::printf(
      "\n  --help       this help; 'cglab SUBCOMMAND --help' for one subcommand\n  --version    print the version and "
      "the credits\n");
}

int run(const std::vector<std::string>& args) {
  try {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
      print_help();
      return 0;
    }
    if (!args.empty() && args[0] == "--version") {
      std::printf("cglab %s\ncredits:\n", CGLAB_VERSION);
      for (const char* line : cglab::kCredits) std::printf("  %s\n", line);
      return 0;
    }
    // No subcommand, or options only: the launcher, which owns those options.
    const bool launcher = args.empty() || args[0].rfind("-", 0) == 0;
    const std::string name = launcher ? "launch" : args[0];
    for (const auto& c : cglab::commands()) {
      if (name == c.name) return c.run(std::span<const std::string>(args).subspan(launcher ? 0 : 1));
    }
    std::vector<std::string> names;
    for (const auto& c : cglab::commands()) names.emplace_back(c.name);
    throw cglab::UsageError("unknown subcommand " + cglab::quote_token(name) + cglab::did_you_mean(name, names) +
                            " (see 'cglab --help')");
  } catch (const cglab::UsageError& e) {
    std::fprintf(stderr, "cglab: %s\n", cglab::escape_for_message(e.what()).c_str());
    return 2;
  } catch (const cglab::MemoryBudgetError& e) {  // over the memory budget (core/memory_budget.h)
    std::fprintf(stderr, "cglab: %s\n", cglab::escape_for_message(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "cglab: out of memory (is a count or size in the input too large?)\n");
    return 1;
  } catch (const std::exception& e) {
    // Escaped: a message may quote a command-line argument or an input's bytes.
    std::fprintf(stderr, "cglab: %s\n", cglab::escape_for_message(e.what()).c_str());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  cglab::prepare_standard_output();
  const int status = run(std::vector<std::string>(argv + 1, argv + argc));
  try {
    cglab::close_standard_output();
  } catch (const std::exception& e) {
    // A command that failed has said why in its one line; stdout's state then adds nothing.
    if (status == 0) std::fprintf(stderr, "cglab: %s\n", e.what());
    return 1;
  }
  return status;
}
