// `cglab raster render --size WxH --tri X0,Y0,X1,Y1,X2,Y2 --colors R0,G0,B0,R1,G1,B1,R2,G2,B2 -o OUT.png`
// (docs/reference.md, "Raster"): scan-converts triangles into a black simulated frame buffer with the
// Assignment 1 algorithm (raster/scan_convert.h), in the order given, and writes it as a PNG.
// `cglab raster trace` (same options, one triangle; docs/reference.md, "Raster"):
// the algorithm's values on every scan line it visits, as JSON (raster/scan_trace.h).
#include <cstdio>
#include <string>
#include <vector>

#include "app/args.h"
#include "core/json.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/text_input.h"
#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"
#include "raster/scan_trace.h"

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
      parser.fail(option + " expects " + std::to_string(count) + " comma-separated integers from " +
                  std::to_string(min) + " to " + std::to_string(max) + ", found " + quote_token(token) + " in " +
                  quote_token(text));
    values.push_back(int(*value));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count)
    parser.fail(option + " expects " + std::to_string(count) + " comma-separated integers, found " +
                std::to_string(values.size()) + " in " + quote_token(text));
  return values;
}

// The triangles of --tri/--colors (the k-th --colors goes with the k-th --tri; none: red, green, blue).
std::vector<raster::Triangle> parse_triangles(const ArgParser& parser) {
  const auto& triangles = parser.all("--tri");
  const auto& colors = parser.all("--colors");
  if (triangles.empty()) parser.fail("missing --tri X0,Y0,X1,Y1,X2,Y2");
  if (!colors.empty() && colors.size() != triangles.size())
    parser.fail(std::to_string(triangles.size()) + " --tri but " + std::to_string(colors.size()) +
                " --colors (give one --colors per --tri, or none)");
  std::vector<raster::Triangle> result;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto xy = integer_list(parser, "--tri", triangles[t], 6, -raster::kMaxCoordinate, raster::kMaxCoordinate);
    const auto rgb = colors.empty() ? std::vector<int>{255, 0, 0, 0, 255, 0, 0, 0, 255}
                                    : integer_list(parser, "--colors", colors[t], 9, 0, 255);
    raster::Triangle triangle;
    for (std::size_t k = 0; k < 3; ++k)
      triangle[k] = {xy[2 * k], xy[2 * k + 1],
                     Vec3d(double(rgb[3 * k]), double(rgb[3 * k + 1]), double(rgb[3 * k + 2]))};
    result.push_back(triangle);
  }
  return result;
}

// `raster trace` (docs/reference.md, "Raster"): the running values of every scan line the
// algorithm visits inside the frame buffer, as JSON on stdout (raster/scan_trace.h).
void print_trace(int width, int height, const raster::Triangle& triangle) {
  JsonWriter json;
  json.begin_object().key("lines").begin_array();
  for (const raster::ScanLineValues& line :
       raster::trace_scan_lines(width, height, triangle[0], triangle[1], triangle[2]))
    raster::write_json(json, line);
  json.end_array().end_object();
  std::printf("%s\n", json.str().c_str());
}

}  // namespace

int run_raster_command(std::span<const std::string> args) {
  ArgParser parser(
      "raster",
      "raster render --size WxH --tri X0,Y0,X1,Y1,X2,Y2 [--colors R0,G0,B0,R1,G1,B1,R2,G2,B2] ... -o OUT.png\n"
      "       cglab raster trace --size WxH --tri X0,Y0,X1,Y1,X2,Y2 [--colors R0,G0,B0,R1,G1,B1,R2,G2,B2]",
      "render: scan-convert smoothly shaded triangles into a simulated frame buffer (Assignment 1) and\n"
      "write a PNG. Vertices are integer pixels, x from the left and y from the BOTTOM, anywhere within\n"
      "+-" +
          std::to_string(raster::kMaxCoordinate) +
          " (clipped); colors 0-255. The k-th --colors goes with the k-th --tri;\n"
          "without --colors every triangle is red, green, blue. Background black; drawn in order.\n"
          "trace: for one triangle, print as JSON the algorithm's values on every scan line it visits\n"
          "inside the frame buffer (left edge, xL, xR, first and last pixel, edge colors, delta, start).");
  parser.positional("ACTION", "render or trace")
      .option("--size", "WxH", "frame buffer size (default 256x256)")
      .option("--tri", "X0,Y0,X1,Y1,X2,Y2", "a triangle's three vertices (trace: exactly one)", true)
      .option("--colors", "R0,G0,B0,R1,G1,B1,R2,G2,B2", "its vertex colors", true)
      .option("-o", "OUT.png", "output PNG (render; written atomically)");
  add_quiet_option(parser);
  if (!parser.parse(args)) return 0;
  const std::string action = *parser.positional_value("ACTION");
  if (action != "render" && action != "trace")
    parser.fail("unknown action " + quote_token(action) + " (expected: render or trace)");
  const auto [width, height] = parser.get_size("--size", {256, 256}, 1, kMaxImageSide);
  if (action == "trace") {
    if (parser.has("-o")) parser.fail("trace prints JSON on stdout; -o is for render");
    if (parser.all("--tri").size() > 1) parser.fail("trace takes exactly one --tri");
    print_trace(width, height, parse_triangles(parser).front());
    return 0;
  }
  if (!parser.has("-o")) parser.fail("missing -o OUT.png");
  OutputFiles outputs;
  const OutputFiles::Id png = outputs.add(parser.get("-o"));  // checked before any drawing
  // The frame buffer, the image made of it and the PNG being encoded: 3 + 3 + 6 bytes a pixel.
  constexpr std::uint64_t kRenderBytesPerPixel = 12;
  check_memory(
      memory_product(static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height), kRenderBytesPerPixel),
      "a " + std::to_string(width) + "x" + std::to_string(height) + " frame buffer");
  raster::FrameBuffer frame(width, height);
  for (const raster::Triangle& v : parse_triangles(parser)) raster::scan_convert_triangle(frame, v[0], v[1], v[2]);
  outputs.stage(png, encode_png(frame.to_image()));
  outputs.commit();
  report_written(parser, {parser.get("-o")});
  return 0;
}

}  // namespace cglab
