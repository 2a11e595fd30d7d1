// cglab's entry point: dispatches to a subcommand (app/commands/) or, with no arguments, opens the
// launcher window. Errors become one line on stderr: usage errors exit 2, bad input exits 1.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "app/args.h"
#include "app/commands.h"
#include "core/error.h"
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
  std::printf("\n  --help       this help; 'cglab SUBCOMMAND --help' for one subcommand\n  --version    print the version\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
      print_help();
      return 0;
    }
    if (!args.empty() && args[0] == "--version") {
      std::printf("cglab %s\n", CGLAB_VERSION);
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
    throw cglab::UsageError("unknown subcommand '" + name + "'" + cglab::did_you_mean(name, names) + " (see 'cglab --help')");
  } catch (const cglab::UsageError& e) {
    std::fprintf(stderr, "cglab: %s\n", cglab::escape_for_message(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "cglab: out of memory (is a count or size in the input too large?)\n");
    return 1;
  } catch (const std::exception& e) {
    // Escaped (issue 14): a message may quote a command-line argument or an input's bytes.
    std::fprintf(stderr, "cglab: %s\n", cglab::escape_for_message(e.what()).c_str());
    return 1;
  }
}
