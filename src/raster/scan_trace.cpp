// Per-scan-line values of Assignment 1's scan conversion (see scan_trace.h).
#include "raster/scan_trace.h"

#include <algorithm>
#include <array>

namespace cglab::raster {

namespace {

// The spec's interpolation along the edge from a to b (a.y ≤ b.y) at scan line y:
// s·C_b + (1 − s)·C_a with s = (y − a.y)/(b.y − a.y); a horizontal edge has a's color.
Vec3d edge_color(const Vertex& a, const Vertex& b, int y) {
  if (a.y == b.y) return a.color;
  const double s = (double(y) - a.y) / (double(b.y) - a.y);
  return b.color * s + a.color * (1 - s);
}

}  // namespace

const char* edge_name(Edge edge) {
  switch (edge) {
    case Edge::L01:
      return "L01";
    case Edge::L02:
      return "L02";
    case Edge::L12:
      return "L12";
  }
  return "?";
}

std::vector<ScanLineValues> trace_scan_lines(int width, int height, const Vertex& a, const Vertex& b, const Vertex& c) {
  FrameBuffer frame(width, height);
  ScanTrace trace;
  scan_convert_triangle(frame, a, b, c, &trace);
  const Vertex* const input[3] = {&a, &b, &c};
  const Vertex& v0 = *input[trace.order[0]];
  const Vertex& v1 = *input[trace.order[1]];
  const Vertex& v2 = *input[trace.order[2]];

  std::vector<ScanLineValues> lines;
  lines.reserve(trace.lines.size());
  for (const TracedScanLine& traced : trace.lines) {
    ScanLineValues line;
    line.y = traced.y;
    line.x_left = traced.x_left;
    line.x_right = traced.x_right;
    line.first = traced.ceil_x_left;
    line.last = traced.floor_x_right;
    const bool first_half = traced.half == 0;
    const Edge short_edge = first_half ? Edge::L01 : Edge::L12;
    line.edge_left = trace.long_edge_left ? Edge::L02 : short_edge;
    line.edge_right = trace.long_edge_left ? short_edge : Edge::L02;
    if (v0.y == v2.y) {
      // All on one line: the segment from the leftmost to the rightmost vertex, in the order
      // scan_convert's horizontal case takes them (stable by x within the y order).
      std::array<const Vertex*, 3> by_x{&v0, &v1, &v2};
      std::stable_sort(by_x.begin(), by_x.end(), [](const Vertex* p, const Vertex* q) { return p->x < q->x; });
      line.color_left = by_x[0]->color;
      line.color_right = by_x[2]->color;
    } else {
      const Vec3d long_color = edge_color(v0, v2, traced.y);
      const Vec3d short_color = first_half ? edge_color(v0, v1, traced.y) : edge_color(v1, v2, traced.y);
      line.color_left = trace.long_edge_left ? long_color : short_color;
      line.color_right = trace.long_edge_left ? short_color : long_color;
    }
    const double span = line.x_right - line.x_left;
    line.delta = span > 0 ? (line.color_right - line.color_left) / span : Vec3d{};
    line.start = line.color_left + line.delta * (double(line.first) - line.x_left);
    lines.push_back(line);
  }
  return lines;
}

void write_json(JsonWriter& json, const ScanLineValues& line) {
  json.begin_object()
      .key("y")
      .value(line.y)
      .key("edge_left")
      .value(edge_name(line.edge_left))
      .key("xL")
      .value(line.x_left)
      .key("xR")
      .value(line.x_right)
      .key("first")
      .value(line.first)
      .key("last")
      .value(line.last)
      .key("color_L")
      .value(line.color_left)
      .key("color_R")
      .value(line.color_right)
      .key("delta")
      .value(line.delta)
      .key("start")
      .value(line.start)
      .end_object();
}

}  // namespace cglab::raster
