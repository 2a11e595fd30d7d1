// See sketch.h: every shape as triangles through scan_convert_triangle.
#include "raster/sketch.h"

#include <algorithm>
#include <cmath>

#include "raster/scan_convert.h"

namespace cglab::raster {

namespace {

Vec2d plus(Vec2d a, Vec2d b) { return {a.x + b.x, a.y + b.y}; }
Vec2d minus(Vec2d a, Vec2d b) { return {a.x - b.x, a.y - b.y}; }
Vec2d times(Vec2d a, double s) { return {a.x * s, a.y * s}; }
double length(Vec2d a) { return std::hypot(a.x, a.y); }

// Rounded to the nearest pixel and kept well inside the scan converter's coordinate range.
int pixel(double value) {
  const double limit = kMaxCoordinate / 2.0;
  return int(std::lround(std::clamp(value, -limit, limit)));
}

}  // namespace

void Sketch::triangle(Vec2d a, Vec2d b, Vec2d c, Rgb8 color) {
  const Vec3d rgb(color[0], color[1], color[2]);
  scan_convert_triangle(frame_, {pixel(a.x), pixel(a.y), rgb}, {pixel(b.x), pixel(b.y), rgb},
                        {pixel(c.x), pixel(c.y), rgb});
}

void Sketch::disk(Vec2d center, double radius, Rgb8 color) {
  constexpr int kSides = 24;
  Vec2d previous{center.x + radius, center.y};
  for (int k = 1; k <= kSides; ++k) {
    const double angle = 2 * pi * k / kSides;
    const Vec2d next{center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
    triangle(center, previous, next, color);
    previous = next;
  }
}

void Sketch::line(Vec2d a, Vec2d b, double width, Rgb8 color) {
  const Vec2d d = minus(b, a);
  const double n = length(d);
  if (n > 0) {
    const Vec2d side = times(Vec2d(-d.y / n, d.x / n), width / 2);
    triangle(plus(a, side), minus(a, side), minus(b, side), color);
    triangle(plus(a, side), minus(b, side), plus(b, side), color);
  }
  if (width > 2) {
    disk(a, width / 2, color), disk(b, width / 2, color);
    return;
  }
  // Too thin for a disk: the end pixels themselves, which a thin quad's rounded corners can miss.
  for (const Vec2d end : {a, b}) {
    const int x = pixel(end.x), y = pixel(end.y);
    if (x >= 0 && y >= 0 && x < frame_.width() && y < frame_.height()) frame_.set_pixel(x, y, color);
  }
}

void Sketch::arrow(Vec2d from, Vec2d to, double width, double head, Rgb8 color) {
  const Vec2d d = minus(to, from);
  const double n = length(d);
  if (n == 0) return;
  const Vec2d along = times(d, 1 / n), across(-along.y, along.x);
  const Vec2d base = minus(to, times(along, std::min(head, n)));
  line(from, base, width, color);
  const double half = std::max(head * 0.45, width);
  triangle(to, plus(base, times(across, half)), minus(base, times(across, half)), color);
}

void Sketch::polyline(const std::vector<Vec2d>& points, double width, Rgb8 color, double dash) {
  double travelled = 0;  // along the whole polyline, for the dash pattern
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec2d a = points[k - 1], d = minus(points[k], a);
    const double n = length(d);
    if (dash <= 0) {
      line(a, points[k], width, color);
      continue;
    }
    // Pieces of this segment inside the "on" halves of the period 2·dash.
    for (double s = 0; s < n;) {
      const double phase = std::fmod(travelled + s, 2 * dash);
      const double piece = std::min(n - s, (phase < dash ? dash : 2 * dash) - phase);
      if (phase < dash) line(plus(a, times(d, s / n)), plus(a, times(d, (s + piece) / n)), width, color);
      s += std::max(piece, 1e-9 * (1 + n));  // always forward, even where rounding makes a piece vanish
    }
    travelled += n;
  }
}

void Sketch::digits(Vec2d corner, std::string_view text, int size, Rgb8 color) {
  // Rows top to bottom, bit 2 the left column.
  static constexpr unsigned char kFont[10][5] = {{7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7},
                                                 {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1},
                                                 {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};
  const int left = pixel(corner.x), bottom = pixel(corner.y);
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] < '0' || text[k] > '9') continue;
    const auto& glyph = kFont[text[k] - '0'];
    for (int row = 0; row < 5; ++row)
      for (int column = 0; column < 3; ++column) {
        if (!(glyph[row] >> (2 - column) & 1)) continue;
        const int x0 = left + (int(k) * 4 + column) * size, y0 = bottom + (4 - row) * size;
        for (int y = std::max(0, y0); y < std::min(frame_.height(), y0 + size); ++y)
          for (int x = std::max(0, x0); x < std::min(frame_.width(), x0 + size); ++x) frame_.set_pixel(x, y, color);
      }
  }
}

}  // namespace cglab::raster
