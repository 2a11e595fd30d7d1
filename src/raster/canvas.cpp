// The raster lab's drawing session (see canvas.h).
#include "raster/canvas.h"

namespace cglab::raster {

void Canvas::resize(int width, int height) {
  if (width == frame_.width() && height == frame_.height()) return;
  frame_ = FrameBuffer(width, height);
  redraw();
}

bool Canvas::click(const Vertex& vertex) {
  pending_.push_back(vertex);
  if (pending_.size() < 3) return false;
  const Triangle triangle{pending_[0], pending_[1], pending_[2]};
  pending_.clear();
  add(triangle);
  return true;
}

void Canvas::add(const Triangle& triangle) {
  ScanTrace trace;
  scan_convert_triangle(frame_, triangle[0], triangle[1], triangle[2], &trace);
  triangles_.push_back(triangle);
  last_trace_ = std::move(trace);
}

bool Canvas::move_last_vertex(std::size_t index, int x, int y) {
  if (triangles_.empty() || index > 2) return false;
  Vertex& v = triangles_.back()[index];
  v.x = x, v.y = y;
  redraw();
  return true;
}

void Canvas::undo() {
  if (!pending_.empty()) {
    pending_.clear();
    return;
  }
  if (triangles_.empty()) return;
  triangles_.pop_back();
  redraw();
}

void Canvas::clear() {
  pending_.clear();
  triangles_.clear();
  redraw();
}

FrameBuffer Canvas::frame_before_last() const {
  FrameBuffer frame(frame_.width(), frame_.height());
  for (std::size_t k = 0; k + 1 < triangles_.size(); ++k)
    scan_convert_triangle(frame, triangles_[k][0], triangles_[k][1], triangles_[k][2]);
  return frame;
}

void Canvas::redraw() {
  frame_.clear();
  last_trace_.reset();
  const std::vector<Triangle> triangles = std::move(triangles_);
  triangles_.clear();
  for (const Triangle& t : triangles) add(t);
}

}  // namespace cglab::raster
