// Flat-colored 2D shapes — triangles, thick lines, disks, arrows, polylines, digits — drawn into a frame
// buffer with Assignment 1's own scan converter (scan_convert.h): every shape is a few triangles
// whose vertices are rounded to whole pixels, so what is filled follows the spec's coverage rule
// (a vertex's own pixel included) and later shapes paint over earlier ones. This is how cglab
// draws figures without GL (`cglab homework --figure`). Coordinates are pixels,
// x from the left and y from the bottom, as the frame buffer's.
#pragma once

#include <string_view>
#include <vector>

#include "core/math/vec.h"
#include "raster/frame_buffer.h"

namespace cglab::raster {

class Sketch {
 public:
  explicit Sketch(FrameBuffer& frame) : frame_(frame) {}

  void triangle(Vec2d a, Vec2d b, Vec2d c, Rgb8 color);
  // A segment `width` pixels wide with round ends.
  void line(Vec2d a, Vec2d b, double width, Rgb8 color);
  void disk(Vec2d center, double radius, Rgb8 color);
  // A line from `from` to the base of a head `head` pixels long whose tip is exactly `to`.
  void arrow(Vec2d from, Vec2d to, double width, double head, Rgb8 color);
  // Lines through consecutive points (round joints); dashed when `dash` > 0 (dash and gap lengths).
  void polyline(const std::vector<Vec2d>& points, double width, Rgb8 color, double dash = 0);

  // Decimal digits (other characters leave a gap) in a built-in 3 × 5 font, each font pixel a
  // `size` × `size` block, the text's lower left corner at `corner`; clipped to the frame buffer.
  void digits(Vec2d corner, std::string_view text, int size, Rgb8 color);

  FrameBuffer& frame() { return frame_; }

 private:
  FrameBuffer& frame_;
};

}  // namespace cglab::raster
