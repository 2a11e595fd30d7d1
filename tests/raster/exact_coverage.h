// Independent references for the scan-converter tests: which pixels a closed triangle contains and
// what color the affine interpolation gives there, computed per pixel from integer edge functions
// (exact in 64 bits) — no scan lines, no DDA, nothing shared with src/raster.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"

namespace cglab::raster::testing {

// Twice the signed area of (a, b, p): > 0 when p lies left of the directed line a → b.
inline std::int64_t edge_function(const Vertex& a, const Vertex& b, std::int64_t px, std::int64_t py) {
  return (std::int64_t(b.x) - a.x) * (py - a.y) - (std::int64_t(b.y) - a.y) * (px - a.x);
}

// The pixel center (px, py) lies in the closed triangle (for zero area: on the segment the three
// points span, which the bounding box test completes).
inline bool inside_closed_triangle(const Vertex& a, const Vertex& b, const Vertex& c, std::int64_t px,
                                   std::int64_t py) {
  const std::int64_t e0 = edge_function(a, b, px, py), e1 = edge_function(b, c, px, py),
                     e2 = edge_function(c, a, px, py);
  const bool all_nonnegative = e0 >= 0 && e1 >= 0 && e2 >= 0, all_nonpositive = e0 <= 0 && e1 <= 0 && e2 <= 0;
  if (!all_nonnegative && !all_nonpositive) return false;
  return px >= std::min({a.x, b.x, c.x}) && px <= std::max({a.x, b.x, c.x}) && py >= std::min({a.y, b.y, c.y}) &&
         py <= std::max({a.y, b.y, c.y});
}

// The affine function of the vertex colors at the pixel center (barycentric weights from the exact
// integer edge functions; only for triangles with area).
inline double affine_color(const Vertex& a, const Vertex& b, const Vertex& c, int channel, int x, int y) {
  const long double w0 = edge_function(b, c, x, y), w1 = edge_function(c, a, x, y), w2 = edge_function(a, b, x, y);
  return double((w0 * a.color[channel] + w1 * b.color[channel] + w2 * c.color[channel]) / (w0 + w1 + w2));
}

// The frame buffer as text, top row first: '#' for a pixel that is not black, '.' otherwise;
// one line per row, each ending in '\n'.
inline std::string ascii(const FrameBuffer& frame) {
  std::string text;
  for (int y = frame.height() - 1; y >= 0; --y) {
    for (int x = 0; x < frame.width(); ++x) {
      const Rgb8 p = frame.pixel(x, y);
      text += (p[0] | p[1] | p[2]) ? '#' : '.';
    }
    text += '\n';
  }
  return text;
}

}  // namespace cglab::raster::testing
