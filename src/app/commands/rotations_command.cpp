// `cglab rotations dump --input "+X +Y -Z ..." [--json]` (CONTRACTS.md, "Rotations"): renders one
// frame of the rotations lab offscreen with a real GL context after the inputs, and prints the
// view matrix and each helicopter's stored state with its modelview read back from GL just before
// its geometry. The output is JSON with or without --json (the contract's only format).
#include <cstdio>

#include "app/args.h"
#include "app/lab_frames.h"
#include "app/lab_session.h"
#include "core/json.h"
#include "labs/rotations/rotations_lab.h"

namespace cglab {

namespace {

std::string dump_json(const RotationsLab& lab) {
  const auto& fleet = lab.fleet();
  const auto& readback = lab.readback();
  JsonWriter json;
  json.begin_object().key("inputs").begin_array();
  for (const auto& input : fleet.history()) json.value(input.name());
  json.end_array();
  json.key("view").value(readback.view);
  json.key("helicopters").begin_array();
  for (std::size_t i = 0; i < rotations::HelicopterFleet::kCount; ++i) {
    json.begin_object().key("scheme").value(fleet.orientation(i).scheme()).key("modelview").value(readback.modelviews[i]);
    switch (i) {
      case 0: json.key("angles_deg").value(fleet.euler().angles_degrees()); break;
      case 1: json.key("matrix").value(fleet.local_matrix().matrix()); break;
      case 2: json.key("matrix").value(fleet.world_matrix().matrix()); break;
      case 3: json.key("quaternion").value(fleet.quaternion().quaternion()); break;
      default: break;
    }
    json.key("position").value(fleet.position(i));
    json.key("drift").value(fleet.orientation(i).drift());
    json.end_object();
  }
  json.end_array().end_object();
  return json.str();
}

}  // namespace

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

  RotationsLab lab;
  if (print_lab_lists(parser, lab)) return 0;
  render_single_frame(parser, lab, width, height, [] {});
  std::printf("%s\n", dump_json(lab).c_str());
  return 0;
}

}  // namespace cglab
