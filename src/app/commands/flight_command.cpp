// `cglab flight dump --input "ACTION ..." [--json]` (docs/reference.md, "Flight"): renders one frame of
// the flight lab offscreen with a real GL context after the inputs, and prints the camera, the
// helicopters' poses and subpart angles, and every scene-graph node's modelview as read back from
// GL (glGetFloatv) when that node was drawn in the main pass. JSON with or without --json.
#include "app/args.h"
#include "app/lab_host.h"

namespace cglab {

int run_flight_command(std::span<const std::string> args) {
  ArgParser parser(
      "flight", "flight dump --input \"ACTION ...\" [--json] [--size WxH]",
      "Render one frame of the flight lab offscreen after the inputs and print JSON: the camera\n"
      "(follows, azimuth_deg, elevation_deg, distance; C = Rd*Re*Td and its frame T), the helicopters'\n"
      "poses and subpart angles, and each scene-graph node's modelview read back from GL in the main pass.");
  return run_lab_dump(parser, args, "flight");
}

}  // namespace cglab
