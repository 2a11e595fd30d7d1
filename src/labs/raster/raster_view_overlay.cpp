// RasterView's teaching overlay, drawn with GL lines over the frame buffer (it is annotation, not
// triangle drawing; off by default, key `o`): the frame-buffer border and, for the last triangle, its
// edges — L02 orange, L01 and L12 blue — and on every visible scan line the exact intersections
// xL and xR (ticks in their edge's color), the line between them, and the outline of the span of
// pixels ⌈xL⌉ … ⌊xR⌋ that was set. In step mode the pixel grid, only the lines reached so far,
// and the current line and pixel outlined in yellow. The crosses of pending clicks are input feedback, not overlay:
// they show with the overlay off too, and only until the third click makes the triangle.
#include <algorithm>

#include "gl/draw.h"
#include "gl/gl.h"
#include "labs/raster/raster_view.h"

namespace cglab {

namespace {

constexpr float kLongEdge[3] = {1.0f, 0.62f, 0.15f};
constexpr float kShortEdges[3] = {0.35f, 0.75f, 1.0f};

void color(const float (&rgb)[3], float alpha) { glColor4f(rgb[0], rgb[1], rgb[2], alpha); }

}  // namespace

void RasterView::draw_overlay(const Placement& where, int window_width, int window_height) const {
  gl::DebugGroup group("overlay");
  const raster::Canvas& canvas = model_.canvas();
  const bool overlay = model_.overlay();
  const int width = model_.width();
  const gl::PixelProjection pixels(window_width, window_height);
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_LINE_BIT | GL_CURRENT_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(1.f);
  // Points in frame-buffer pixel units, pixel (x, y) centered on (x, y).
  auto point = [&](double x, double y) { glVertex2d(where.window_x(x), where.window_y(y)); };

  // The frame buffer's border through the centers of the window pixels just outside it, so that
  // it never covers a frame-buffer pixel.
  if (overlay) {
    const double left = where.origin_x - 0.5, bottom = where.origin_y - 0.5;
    const double right = where.origin_x + width * where.zoom + 0.5,
                 top = where.origin_y + model_.height() * where.zoom + 0.5;
    glBegin(GL_LINE_LOOP);
    glColor4f(0.55f, 0.57f, 0.6f, 1.f);
    glVertex2d(left, bottom);
    glVertex2d(right, bottom);
    glVertex2d(right, top);
    glVertex2d(left, top);
    glEnd();
  }

  // Step mode: the pixel grid, so that a step's pixel and a span's ⌈xL⌉ … ⌊xR⌋ can be counted.
  if (overlay && model_.steps() && where.zoom >= 4) {
    const int height = model_.height();
    glBegin(GL_LINES);
    glColor4f(1.f, 1.f, 1.f, 0.1f);
    for (int x = 0; x <= width; ++x) point(x - 0.5, -0.5), point(x - 0.5, height - 0.5);
    for (int y = 0; y <= height; ++y) point(-0.5, y - 0.5), point(width - 0.5, y - 0.5);
    glEnd();
  }

  const double arm = std::max(0.6, 4.0 / where.zoom);
  glBegin(GL_LINES);  // pending clicks: crosses
  glColor4f(1.f, 1.f, 0.3f, 1.f);
  for (const raster::Vertex& v : canvas.pending()) {
    point(v.x - arm, v.y), point(v.x + arm, v.y);
    point(v.x, v.y - arm), point(v.x, v.y + arm);
  }
  glEnd();

  const auto& trace = canvas.last_trace();
  if (overlay && trace && !canvas.triangles().empty()) {
    const raster::Triangle& t = canvas.triangles().back();
    const raster::Vertex &v0 = t[std::size_t(trace->order[0])], &v1 = t[std::size_t(trace->order[1])],
                         &v2 = t[std::size_t(trace->order[2])];
    // Step mode: the lines up to the current step's (the steps list the same lines as the trace).
    const raster::ScanSteps::Step* current = model_.current_step();
    const auto& steps = model_.steps();
    const std::size_t lines_shown = !steps ? trace->lines.size() : current ? current->line + 1 : 0;
    // Per scan line details only where pixels are large enough to tell them apart.
    if (where.zoom >= 4) {
      glBegin(GL_LINES);
      for (std::size_t index = 0; index < std::min(lines_shown, trace->lines.size()); ++index) {
        const raster::TracedScanLine& line = trace->lines[index];
        const double y = line.y;
        if (line.first <= line.last) {  // the span's outline
          glColor4f(1.f, 1.f, 1.f, 0.45f);
          const double l = line.first - 0.5, r = line.last + 0.5, b = y - 0.5, top = y + 0.5;
          point(l, b), point(r, b), point(r, b), point(r, top), point(r, top), point(l, top), point(l, top),
              point(l, b);
        }
        glColor4f(1.f, 1.f, 1.f, 0.8f);  // the scan line between its two intersections
        point(std::max(line.x_left, -1.0), y), point(std::min(line.x_right, double(width)), y);
        const double tick = 0.3;
        color(trace->long_edge_left ? kLongEdge : kShortEdges, 1.f);
        if (line.x_left >= -0.5) point(line.x_left, y - tick), point(line.x_left, y + tick);
        color(trace->long_edge_left ? kShortEdges : kLongEdge, 1.f);
        if (line.x_right <= width - 0.5) point(line.x_right, y - tick), point(line.x_right, y + tick);
      }
      glEnd();
    }
    if (current) {  // the current line, and the current pixel
      const double y = steps->lines()[current->line].y;
      glLineWidth(2.f);
      glBegin(GL_LINES);
      glColor4f(1.f, 0.9f, 0.2f, 0.9f);
      const double l = current->x == raster::ScanSteps::kLineStart ? -0.5 : current->x - 0.5;
      const double r = current->x == raster::ScanSteps::kLineStart ? width - 0.5 : current->x + 0.5;
      point(l, y - 0.5), point(r, y - 0.5), point(r, y - 0.5), point(r, y + 0.5);
      point(r, y + 0.5), point(l, y + 0.5), point(l, y + 0.5), point(l, y - 0.5);
      glEnd();
    }
    glLineWidth(2.f);
    glBegin(GL_LINES);
    color(kShortEdges, 0.9f);
    point(v0.x, v0.y), point(v1.x, v1.y);
    point(v1.x, v1.y), point(v2.x, v2.y);
    color(kLongEdge, 0.9f);
    point(v0.x, v0.y), point(v2.x, v2.y);
    glEnd();
  }
  glPopAttrib();
}

}  // namespace cglab
