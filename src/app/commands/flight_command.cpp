// `cglab flight dump --input "ACTION ..." [--json]` (CONTRACTS.md, "Flight"): renders one frame of
// the flight lab offscreen with a real GL context after the inputs, and prints the camera, the
// helicopters' poses and subpart angles, and every scene-graph node's modelview as read back from
// GL (glGetFloatv) when that node was drawn in the main pass. JSON with or without --json.
#include <cstdio>

#include "app/args.h"
#include "app/lab_frames.h"
#include "app/lab_session.h"
#include "core/json.h"
#include "gl/gl.h"
#include "labs/flight/flight_lab.h"

namespace cglab {

namespace {

std::string dump_json(const FlightLab& lab, const Mat4d& projection) {
  const flight::FlightScene& scene = lab.scene();
  const helicopter::Model& model = scene.model();
  JsonWriter json;
  json.begin_object();
  const auto& cam = scene.camera;
  json.key("camera").begin_object();
  json.key("follows").value(cam.follows).key("azimuth_deg").value(cam.azimuth_deg).key("elevation_deg").value(cam.elevation_deg);
  json.key("distance").value(cam.distance).key("chase").value(cam.chase);
  json.key("C").value(flight::camera_offset(cam));
  json.key("T").value(flight::camera_frame(cam, scene.followed().pose));
  json.end_object();
  json.key("projection").value(projection);
  const auto& light = scene.light;
  json.key("light").begin_object().key("position").value(light.position).key("ambient").value(light.ambient);
  json.key("diffuse").value(light.diffuse).key("specular").value(light.specular).end_object();
  json.key("helicopters").begin_array();
  for (const auto& h : scene.helicopters) {
    json.begin_object().key("pose").value(h.pose).key("rotors_spinning").value(h.rotors_spinning).key("parts").begin_array();
    for (std::size_t p = 1; p < model.parts.size(); ++p)
      json.begin_object().key("path").value(model.parts[p].path).key("angle_deg").value(h.angles_deg[p])
          .key("attachment").value(model.parts[p].attachment).key("axis").value(model.parts[p].joint.axis).end_object();
    json.end_array().end_object();
  }
  json.end_array();
  json.key("ground_y").value(scene.ground.y);
  json.key("nodes").begin_array();
  for (const auto& n : lab.main_pass_nodes()) json.begin_object().key("path").value(n.path).key("modelview").value(n.modelview).end_object();
  json.end_array().end_object();
  return json.str();
}

}  // namespace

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

  FlightLab lab;
  if (print_lab_lists(parser, lab)) return 0;
  Mat4d projection;
  render_single_frame(parser, lab, width, height, [&] { projection = gl::current_projection(); });
  std::printf("%s\n", dump_json(lab, projection).c_str());
  return 0;
}

}  // namespace cglab
