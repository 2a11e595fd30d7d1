// `cglab flight dump --input "ACTION ..." [--json]` (CONTRACTS.md, "Flight"): renders one frame of
// the flight lab offscreen with a real GL context after the inputs, and prints the camera, the
// helicopters' poses and subpart angles, and every scene-graph node's modelview as read back from
// GL (glGetFloatv) when that node was drawn in the main pass. JSON with or without --json.
#include <cstdio>

#include "app/args.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "core/json.h"

namespace cglab {

int run_flight_command(std::span<const std::string> args) {
  ArgParser parser("flight", "flight dump --input \"ACTION ...\" [--json] [--size WxH]",
                   "Render one frame of the flight lab offscreen after the inputs and print JSON: the camera\n"
                   "(follows, azimuth_deg, elevation_deg, distance; C = Rd*Re*Td and its frame T), the helicopters'\n"
                   "poses and subpart angles, and each scene-graph node's modelview read back from GL in the main pass.");
  parser.positional("SUBCOMMAND", "dump")
      .flag("--json", "print JSON (the only format; accepted for the contract's spelling)")
      .option("--size", "WxH", "offscreen framebuffer size (default 640x480)");
  add_lab_options(parser);
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("SUBCOMMAND") != "dump")
    parser.fail("unknown flight subcommand '" + *parser.positional_value("SUBCOMMAND") + "' (expected dump)");
  const auto [width, height] = parser.get_size("--size", {640, 480}, 2, 8192);

  const auto lab = create_lab("flight");
  if (print_lab_lists(parser, *lab)) return 0;
  JsonWriter json;
  // The lab writes its state: the model's camera and scene, the view's projection and node
  // modelviews read back from GL (CONTRACTS.md).
  render_single_frame(parser, *lab, width, height, [&] {
    json.begin_object();
    lab->inspect(json);
    json.end_object();
  });
  std::printf("%s\n", json.str().c_str());
  return 0;
}

}  // namespace cglab
