// See homework_figure.h: the three panels, projected as the header's layout says and painted
// back to front with raster::Sketch.
#include "homework/homework_figure.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math/mat.h"
#include "raster/sketch.h"

namespace cglab::homework {

namespace {

// Where slot j of the header's layout lies, in pixels (y from the bottom).
struct Slot {
  double left, bottom, width, height;
};

Slot slot(int j, int count, int width, int height) {
  const double w = width, h = height;
  if (std::min(w / count, h) >= std::min(w, h / count)) return {j * w / count, 0, w / count, h};
  return {0, h - (j + 1) * h / count, w, h / count};
}

// World point → figure pixel for one slot (the header's layout).
class PanelProjection {
 public:
  PanelProjection(const Slot& slot, const FigureOptions& options)
      : view_(look_at(options.eye, Vec3d(0, 0, 0), Vec3d(0, 1, 0)).linear()),
        center_(kFigureCenter),
        pixel_x_(slot.left + slot.width / 2),
        pixel_y_(slot.bottom + slot.height / 2),
        scale_(std::min(slot.width, slot.height) / options.span) {}
  Vec2d operator()(const Vec3d& p) const {
    const Vec3d q = view_ * (p - center_);
    return {pixel_x_ + scale_ * q.x, pixel_y_ + scale_ * q.y};
  }
  double scale() const { return scale_; }

 private:
  Mat3d view_;
  Vec3d center_;
  double pixel_x_, pixel_y_, scale_;
};

Vec3d centroid(const Points& p) { return (p[0] + p[1] + p[2]) / 3.0; }

// Line widths and sizes in pixels, from the panel's scale so small figures stay readable.
struct Pens {
  double thick, thin, head;
  int digit;  // font pixel size
  explicit Pens(double scale)
      : thick(std::max(1.0, scale / 4)),
        thin(std::max(1.0, scale / 8)),
        head(std::max(4.0, scale * 0.9)),
        digit(std::max(1, int(std::lround(scale / 6)))) {}
};

constexpr raster::Rgb8 kLabelColor{200, 200, 205};
constexpr raster::Rgb8 kAwayColor{115, 40, 110};  // the rejected normal, pointing away from the reader

void draw_axes(raster::Sketch& sketch, const PanelProjection& at, const Pens& pens) {
  const Vec3d origin(0, 0, 0);
  for (int k = 0; k < 3; ++k) {
    Vec3d axis(0, 0, 0);
    axis[std::size_t(k)] = kAxisLength;
    const raster::Rgb8 dim{std::uint8_t(kAxisColors[k][0] / 2), std::uint8_t(kAxisColors[k][1] / 2),
                           std::uint8_t(kAxisColors[k][2] / 2)};
    sketch.polyline({at(origin), at(-axis * 0.5)}, pens.thin, dim, pens.head * 0.5);  // the negative half, dashed
    sketch.arrow(at(origin), at(axis), pens.thin, pens.head, kAxisColors[k]);
  }
}

// Where the reader is: an eye beyond the +z axis, looking back along −z.
void draw_reader(raster::Sketch& sketch, const PanelProjection& at, const Pens& pens) {
  const Vec2d eye = at(Vec3d(0, 0, kAxisLength + 3));
  sketch.disk(eye, pens.head * 0.8, {240, 240, 240});
  sketch.disk(eye, pens.head * 0.4, {30, 30, 40});
}

void draw_triangle(raster::Sketch& sketch, const PanelProjection& at, const Points& p, raster::Rgb8 color) {
  sketch.triangle(at(p[0]), at(p[1]), at(p[2]), color);
}

void draw_normal(raster::Sketch& sketch, const PanelProjection& at, const Pens& pens, const Points& p, const Vec3d& n,
                 raster::Rgb8 color = kNormalColor, double dash = 0) {
  const Vec3d from = centroid(p), to = from + normalize(n) * kNormalLength;
  if (dash > 0)
    sketch.polyline({at(from), at(to)}, pens.thin, color, dash);
  else
    sketch.arrow(at(from), at(to), pens.thick, pens.head, color);
}

// The vertex numbers 0, 1, 2 just outside the corners (never on a corner's own pixel).
void draw_vertex_numbers(raster::Sketch& sketch, const PanelProjection& at, const Pens& pens, const Points& p) {
  const Vec2d middle = at(centroid(p));
  for (int k = 0; k < 3; ++k) {
    const Vec2d corner = at(p[std::size_t(k)]);
    const double dx = corner.x - middle.x, dy = corner.y - middle.y, d = std::max(1e-9, std::hypot(dx, dy));
    const double reach = 6.0 * pens.digit;
    const Vec2d label{corner.x + dx / d * reach - 1.5 * pens.digit, corner.y + dy / d * reach - 2.5 * pens.digit};
    sketch.digits(label, std::to_string(k), pens.digit, kLabelColor);
  }
}

// The turn R in the y = 0 plane: an arc from P0' 's direction to +z at half |P0'|, with its head.
void draw_rotation(raster::Sketch& sketch, const PanelProjection& at, const Pens& pens, const Solution& s) {
  const Vec3d edge = s.translated[0] - s.translated[1];
  const double radius = length(edge) / 2;
  const double start = std::atan2(edge.x, edge.z);  // from +z toward +x, as Ry measures it
  const double end = start + s.angle;               // Ry(θ) adds θ: it ends on +z
  std::vector<Vec2d> arc;
  constexpr int kSteps = 48;
  for (int k = 0; k <= kSteps; ++k) {
    const double a = start + (end - start) * k / kSteps;
    arc.push_back(at(s.translated[1] + Vec3d(radius * std::sin(a), 0, radius * std::cos(a))));
  }
  sketch.polyline(std::vector<Vec2d>(arc.begin(), arc.end() - 4), pens.thick, kRotationColor);
  sketch.arrow(arc[arc.size() - 5], arc.back(), pens.thick, pens.head, kRotationColor);
}

}  // namespace

raster::FrameBuffer render_figure(const Solution& s, int width, int height, const FigureOptions& options) {
  if (width < kFigureMinWidth || height < kFigureMinHeight)
    throw Error("homework figure: " + std::to_string(width) + "x" + std::to_string(height) +
                " is too small (at least " + std::to_string(kFigureMinWidth) + "x" + std::to_string(kFigureMinHeight) +
                ")");
  if (options.step < -1 || options.step > 2)
    throw Error("homework figure: step " + std::to_string(options.step) + " is not one of -1 (all), 0, 1, 2");
  if (!(options.span > 0)) throw Error("homework figure: the span must be positive");
  raster::FrameBuffer frame(width, height);
  frame.clear(kBackground);
  raster::Sketch sketch(frame);
  const Vec3d n_rotated = s.R.linear() * s.n;
  const int count = options.step < 0 ? 3 : 1;
  for (int j = 0; j < count; ++j) {
    const int panel = options.step < 0 ? j : options.step;
    const Slot where = slot(j, count, width, height);
    const PanelProjection at(where, options);
    const Pens pens(at.scale());
    if (options.axes) {
      draw_axes(sketch, at, pens);
      draw_reader(sketch, at, pens);
    }
    sketch.digits({std::floor(where.left) + 2 * pens.digit, where.bottom + where.height - 7.0 * pens.digit},
                  std::to_string(panel + 1), pens.digit, kLabelColor);
    if (panel == 0) {
      // Question 2's other candidate first, dashed: behind the triangle, away from the reader.
      if (options.normals) draw_normal(sketch, at, pens, s.p, -s.n, kAwayColor, pens.head * 0.4);
      draw_triangle(sketch, at, s.p, kTriangleColor);
      if (options.normals) draw_normal(sketch, at, pens, s.p, s.n);
      draw_vertex_numbers(sketch, at, pens, s.p);
    } else if (panel == 1) {
      draw_triangle(sketch, at, s.p, kEarlierColor);
      sketch.arrow(at(s.p[1]), at(s.translated[1]), pens.thick, pens.head, kTranslationColor);
      draw_triangle(sketch, at, s.translated, kTriangleColor);
      if (options.normals) draw_normal(sketch, at, pens, s.translated, s.n);
      draw_vertex_numbers(sketch, at, pens, s.translated);
    } else {
      draw_triangle(sketch, at, s.translated, kEarlierColor);
      draw_triangle(sketch, at, s.rotated, kTriangleColor);
      draw_rotation(sketch, at, pens, s);  // in front: the arc lies on the reader's side of P'''s plane
      if (options.normals) draw_normal(sketch, at, pens, s.rotated, n_rotated);
      draw_vertex_numbers(sketch, at, pens, s.rotated);
    }
  }
  for (int j = 1; j < count; ++j) {  // separators
    const Slot where = slot(j, count, width, height);
    if (where.bottom == 0) {
      const double x = std::floor(where.left) - 0.5;
      sketch.line({x, 0}, {x, double(height)}, 1, {60, 62, 70});
    } else {
      const double y = std::floor(where.bottom + where.height) - 0.5;
      sketch.line({0, y}, {double(width), y}, 1, {60, 62, 70});
    }
  }
  return frame;
}

Image draw_figure(const Solution& s, int width, int height, const FigureOptions& options) {
  return render_figure(s, width, height, options).to_image();
}

}  // namespace cglab::homework
