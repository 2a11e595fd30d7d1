// `cglab raster render --size WxH --tri X0,Y0,X1,Y1,X2,Y2 --colors R0,G0,B0,R1,G1,B1,R2,G2,B2 -o OUT.png`
// (CONTRACTS.md "Raster"): scan-converts triangles into a black simulated frame buffer with the
// Assignment 1 algorithm (raster/scan_convert.h), in the order given, and writes it as a PNG.
#include <cstdio>
#include <string>
#include <vector>

#include "app/args.h"
#include "core/output_file.h"
#include "core/text_input.h"
#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"

namespace cglab {

namespace {

// Exactly `count` comma-separated integers in [min, max], or a usage error naming the option.
std::vector<int> integer_list(const ArgParser& parser, const std::string& option, const std::string& text,
                              std::size_t count, int min, int max) {
  std::vector<int> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string token = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto value = parse_integer(token, min, max);
    if (!value)
      parser.fail(option + " expects " + std::to_string(count) + " comma-separated integers from " + std::to_string(min) +
                  " to " + std::to_string(max) + ", found '" + token + "' in '" + text + "'");
    values.push_back(int(*value));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count)
    parser.fail(option + " expects " + std::to_string(count) + " comma-separated integers, found " +
                std::to_string(values.size()) + " in '" + text + "'");
  return values;
}

}  // namespace

int run_raster_command(std::span<const std::string> args) {
  ArgParser parser("raster",
                   "raster render --size WxH --tri X0,Y0,X1,Y1,X2,Y2 [--colors R0,G0,B0,R1,G1,B1,R2,G2,B2] ... -o OUT.png",
                   "Scan-convert smoothly shaded triangles into a simulated frame buffer (Assignment 1) and write\n"
                   "a PNG. Vertices are integer pixels, x from the left and y from the BOTTOM, anywhere within\n"
                   "+-" + std::to_string(raster::kMaxCoordinate) + " (clipped); colors 0-255. The k-th --colors goes with the k-th --tri;\n"
                   "without --colors every triangle is red, green, blue. Background black; drawn in order.");
  parser.positional("ACTION", "render")
      .option("--size", "WxH", "frame buffer size (default 256x256)")
      .option("--tri", "X0,Y0,X1,Y1,X2,Y2", "a triangle's three vertices", true)
      .option("--colors", "R0,G0,B0,R1,G1,B1,R2,G2,B2", "its vertex colors", true)
      .option("-o", "OUT.png", "output PNG (written atomically)");
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("ACTION") != "render")
    parser.fail("unknown action '" + *parser.positional_value("ACTION") + "' (expected: render)");
  if (!parser.has("-o")) parser.fail("missing -o OUT.png");
  OutputFiles outputs;
  const OutputFiles::Id png = outputs.add(parser.get("-o"));
  const auto [width, height] = parser.get_size("--size", {256, 256}, 1, kMaxImageSide);
  const auto& triangles = parser.all("--tri");
  const auto& colors = parser.all("--colors");
  if (triangles.empty()) parser.fail("missing --tri X0,Y0,X1,Y1,X2,Y2");
  if (!colors.empty() && colors.size() != triangles.size())
    parser.fail(std::to_string(triangles.size()) + " --tri but " + std::to_string(colors.size()) +
                " --colors (give one --colors per --tri, or none)");

  raster::FrameBuffer frame(width, height);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto xy = integer_list(parser, "--tri", triangles[t], 6, -raster::kMaxCoordinate, raster::kMaxCoordinate);
    const auto rgb = colors.empty() ? std::vector<int>{255, 0, 0, 0, 255, 0, 0, 0, 255}
                                    : integer_list(parser, "--colors", colors[t], 9, 0, 255);
    raster::Vertex v[3];
    for (std::size_t k = 0; k < 3; ++k)
      v[k] = {xy[2 * k], xy[2 * k + 1], Vec3d(double(rgb[3 * k]), double(rgb[3 * k + 1]), double(rgb[3 * k + 2]))};
    raster::scan_convert_triangle(frame, v[0], v[1], v[2]);
  }
  outputs.stage(png, encode_png(frame.to_image()));
  outputs.commit();
  return 0;
}

}  // namespace cglab
