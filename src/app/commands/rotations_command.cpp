// `cglab rotations dump --input "+X +Y -Z ..." [--json]` (docs/reference.md, "Rotations"): renders one
// frame of the rotations lab offscreen with a real GL context after the inputs, and prints the
// view matrix and each helicopter's stored state with its modelview read back from GL just before
// its geometry. The output is JSON with or without --json (the contract's only format).
#include "app/args.h"
#include "app/lab_host.h"

namespace cglab {

int run_rotations_command(std::span<const std::string> args) {
  ArgParser parser(
      "rotations", "rotations dump --input \"+X +Y -Z ...\" [--json] [--size WxH]",
      "Render one frame of the rotations lab offscreen after the inputs (each 15 degrees about X, Y or Z;\n"
      "+ is counter-clockwise looking down the axis toward the origin) and print JSON: the inputs, the\n"
      "view matrix, and per helicopter its scheme, stored state and GL modelview read back just before\n"
      "its geometry.");
  return run_lab_dump(parser, args, "rotations");
}

}  // namespace cglab
