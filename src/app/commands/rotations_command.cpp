// `cglab rotations dump --input "+X +Y -Z ..." [--json]` (CONTRACTS.md, "Rotations"): renders one
// frame of the rotations lab offscreen with a real GL context after the inputs, and prints the
// view matrix and each helicopter's stored state with its modelview read back from GL just before
// its geometry. The output is JSON with or without --json (the contract's only format).
#include <cstdio>

#include "app/args.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/json.h"

namespace cglab {

int run_rotations_command(std::span<const std::string> args) {
  ArgParser parser("rotations", "rotations dump --input \"+X +Y -Z ...\" [--json] [--size WxH]",
                   "Render one frame of the rotations lab offscreen after the inputs (each 15 degrees about X, Y or Z;\n"
                   "+ is counter-clockwise looking down the axis toward the origin) and print JSON: the inputs, the\n"
                   "view matrix, and per helicopter its scheme, stored state and GL modelview read back just before\n"
                   "its geometry.");
  parser.positional("SUBCOMMAND", "dump")
      .flag("--json", "print JSON (the only format; accepted for the contract's spelling)")
      .option("--size", "WxH", "offscreen framebuffer size (default 640x480)");
  add_lab_options(parser);
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("SUBCOMMAND") != "dump") parser.fail("unknown rotations subcommand '" + *parser.positional_value("SUBCOMMAND") + "' (expected dump)");
  const auto [width, height] = parser.get_size("--size", {640, 480}, 2, 8192);

  const auto lab = create_lab("rotations");
  if (print_lab_lists(parser, *lab)) return 0;
  JsonWriter json;
  // The lab writes its state: the model's inputs, then the view's GL read-backs (CONTRACTS.md).
  render_single_frame(parser, *lab, width, height, [&] {
    json.begin_object();
    lab->inspect(json);
    json.end_object();
  });
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace cglab
