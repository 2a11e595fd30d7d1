// See scan_convert_reference.h. The spec's words are quoted where the code does what they say.
#include "raster/scan_convert_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace cglab::raster {

namespace {

// An edge intersection that is a pixel center in exact arithmetic can come out of the double DDA a
// hair beside it, and ⌈xL⌉ would then miss that pixel. With integer vertices within
// kReferenceMaxCoordinate an intersection that is not a pixel center lies at least 1/(2·10^4) from
// one, and the DDA's rounding stays below 10^−7, so this slack decides ⌈xL⌉, ⌊xR⌋ as exactly as
// the spec means them. A span narrower than it is one point, where ΔR has no direction.
constexpr double kOnPixel = 1e-6;

// One edge crossed by successive scan lines: x and the color, with their per-line ratios.
struct Edge {
  double x, x_step;
  Vec3d color, color_step;
};

// "at scan line y0, L01 intersects the scan line with x-coordinate x0 ... each time the scan moves
// up one line ... adding (x1 − x0)/(y1 − y0)" — and R_L likewise by (R1 − R0)/(y1 − y0).
Edge start_edge(const Vertex& from, const Vertex& to) {
  const double dy = to.y - from.y;  // 0 for a horizontal edge: drawn on its one line, no ratio
  if (dy == 0) return {double(from.x), 0, from.color, {}};
  return {double(from.x), (to.x - from.x) / dy, from.color, (to.color - from.color) / dy};
}

void set_pixel(FrameBuffer& frame, int x, int y, const Vec3d& color) {
  const auto level = [](double c) { return std::uint8_t(std::clamp(std::floor(c + 0.5), 0.0, 255.0)); };
  frame.set_pixel(x, y, {level(color.x), level(color.y), level(color.z)});
}

// "color the pixels from ⌈xL⌉ to ⌊xR⌋", R starting at R_L + (⌈xL⌉ − xL)·ΔR, plus ΔR per pixel —
// those of them in the frame buffer: a span cut on the left starts at its first visible pixel x,
// with R_L + (x − xL)·ΔR.
void fill_span(FrameBuffer& frame, int y, const Edge& left, const Edge& right) {
  if (y < 0 || y >= frame.height()) return;
  const double width = right.x - left.x;
  const Vec3d delta = width < kOnPixel ? Vec3d{} : (right.color - left.color) / width;
  const int first = std::max(int(std::ceil(left.x - kOnPixel)), 0);
  const int last = std::min(int(std::floor(right.x + kOnPixel)), frame.width() - 1);
  Vec3d color = left.color + delta * (first - left.x);
  for (int x = first; x <= last; ++x, color += delta) set_pixel(frame, x, y, color);
}

// "For each scan line" from y_begin to y_end, then one line up: "adding ... to its previous value".
void walk(FrameBuffer& frame, int y_begin, int y_end, Edge& left, Edge& right) {
  for (int y = y_begin; y <= y_end; ++y) {
    fill_span(frame, y, left, right);
    for (Edge* e : {&left, &right}) {
      e->x += e->x_step;
      e->color += e->color_step;
    }
  }
}

}  // namespace

void scan_convert_triangle_reference(FrameBuffer& frame, const Vertex& a, const Vertex& b, const Vertex& c) {
  Vertex v[3] = {a, b, c};
  for (const Vertex& p : v)
    if (std::abs(p.x) > kReferenceMaxCoordinate || std::abs(p.y) > kReferenceMaxCoordinate)
      throw Error("reference scan conversion: vertex beyond ±" + std::to_string(kReferenceMaxCoordinate));
  // "y0 ≤ y1 ≤ y2" (ties keep their order).
  std::stable_sort(v, v + 3, [](const Vertex& p, const Vertex& q) { return p.y < q.y; });

  if (v[0].y == v[2].y) {  // all on one line: the segment from the least x to the greatest
    std::stable_sort(v, v + 3, [](const Vertex& p, const Vertex& q) { return p.x < q.x; });
    for (int k = 0; k < 2; ++k) {  // v0 → v1, then v1 → v2 (which draws v1 last, in its own color)
      Edge left{double(v[k].x), 0, v[k].color, {}}, right{double(v[k + 1].x), 0, v[k + 1].color, {}};
      fill_span(frame, v[0].y, left, right);
    }
    return;
  }

  // "cases with L02 to the left of L01 and L12": vertex 1 right of L02 (seen upward) puts L02
  // left. A zero-area triangle keeps L02 right, so its colors come from the edges through vertex 1.
  const long long side =
      (long long)(v[2].x - v[0].x) * (v[1].y - v[0].y) - (long long)(v[2].y - v[0].y) * (v[1].x - v[0].x);
  const bool long_edge_left = side < 0;
  Edge long_edge = start_edge(v[0], v[2]);

  // "For each scan line from y0 to y1−1: L01 and L02" (skipped when y0 = y1).
  Edge edge01 = start_edge(v[0], v[1]);
  walk(frame, v[0].y, v[1].y - 1, long_edge_left ? long_edge : edge01, long_edge_left ? edge01 : long_edge);
  // "At line y1, the program stops tracking the L01 intersection and initializes the L12
  // intersection." For each scan line from y1 to y2: L12 and L02 (one line when y1 = y2).
  Edge edge12 = start_edge(v[1], v[2]);
  walk(frame, v[1].y, v[2].y, long_edge_left ? long_edge : edge12, long_edge_left ? edge12 : long_edge);
}

}  // namespace cglab::raster
