// The scan conversion's running values per scan line, as Assignment 1 names them — what
// `cglab raster trace` prints (docs/reference.md, "Raster") and what a
// step-through view shows: which edge is on the left (L01/L02/L12), xL and xR, ⌈xL⌉ and ⌊xR⌋,
// the edge colors R_L and R_R, ΔR and the span's initial R = R_L + (⌈xL⌉ − xL)·ΔR.
//
// The lines, their edges and their xL, xR come from the rasterizer itself (scan_convert.h's
// trace), so the trace cannot disagree with what is drawn. The colors are the spec's edge
// interpolation R_L = s·R1 + (1 − s)·R0 (s along the edge) evaluated in double at each line,
// i.e. the exact values the incremental DDA approximates, unrounded.
//
// Conventions where the spec leaves a choice:
//   * lines whose span holds no pixel center (⌈xL⌉ > ⌊xR⌋) are listed like any other;
//   * xR = xL (a vertex line, or a zero-area triangle): ΔR = 0 and the start is R_L;
//   * a zero-area triangle counts L02 as the right edge (scan_convert.h), so R_L comes from the
//     edges through vertex 1;
//   * y0 = y1 = y2: one line from the least to the greatest x, edge_left L12, R_L and R_R the
//     colors of those two vertices (the drawn pixels are colored through the middle vertex).
#pragma once

#include <vector>

#include "core/json.h"
#include "core/math/vec.h"
#include "raster/scan_convert.h"

namespace cglab::raster {

enum class Edge { L01, L02, L12 };
const char* edge_name(Edge edge);

struct ScanLineValues {
  int y = 0;
  Edge edge_left = Edge::L02, edge_right = Edge::L01;  // the two edges the line lies between
  double x_left = 0, x_right = 0;                      // edge intersections, not clipped; x_left ≤ x_right
  int first = 0, last = -1;                            // ⌈xL⌉ and ⌊xR⌋, not clipped (first > last: no pixel)
  Vec3d color_left, color_right;                       // R_L, R_R (and G, B) at xL, xR; levels 0 … 255
  Vec3d delta;                                         // ΔR per pixel to the right
  Vec3d start;                                         // the color at pixel `first`
};

// Scan-converts the triangle into a black width × height frame buffer and returns the values of
// every scan line the algorithm visits inside it, bottom to top. Throws like scan_convert_triangle.
std::vector<ScanLineValues> trace_scan_lines(int width, int height, const Vertex& a, const Vertex& b, const Vertex& c);

// One line as the contract's object {"y", "edge_left", "xL", "xR", "first", "last", "color_L",
// "color_R", "delta", "start"} (`cglab raster trace`, and the raster lab's dump in step mode).
void write_json(JsonWriter& json, const ScanLineValues& line);

}  // namespace cglab::raster
