// The raster lab's drawing session, without GL: the simulated frame buffer, the triangles drawn
// into it so far, and the clicks collected toward the next one — "store three successive mouse
// click coordinates and call your scan conversion routine once three vertices have been
// specified" (Assignment 1). Earlier triangles stay until cleared; undo and resizing redraw them.
#pragma once

#include <optional>
#include <vector>

#include "raster/frame_buffer.h"
#include "raster/scan_convert.h"

namespace cglab::raster {

class Canvas {
 public:
  Canvas(int width, int height) : frame_(width, height) {}

  // A new frame-buffer size: the triangles keep their pixel coordinates and are drawn again
  // (what now falls outside is clipped).
  void resize(int width, int height);
  // One click's vertex; the third one completes the triangle, which is drawn at once.
  // Returns true when it did.
  bool click(const Vertex& vertex);
  void add(const Triangle& triangle);
  // Moves vertex `index` (0-2, click order) of the last triangle, keeping its color, and redraws.
  // Returns false when there is no triangle or the index is out of range.
  bool move_last_vertex(std::size_t index, int x, int y);
  // Takes back the pending clicks if there are any, else the last triangle.
  void undo();
  void clear();

  const FrameBuffer& frame() const { return frame_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const std::vector<Vertex>& pending() const { return pending_; }
  // What the scan converter did for the last triangle (for the teaching overlay); none after clear.
  const std::optional<ScanTrace>& last_trace() const { return last_trace_; }
  // The frame buffer as it was before the last triangle was drawn (for stepping through it).
  FrameBuffer frame_before_last() const;

 private:
  void redraw();

  FrameBuffer frame_;
  std::vector<Triangle> triangles_;
  std::vector<Vertex> pending_;
  std::optional<ScanTrace> last_trace_;
};

}  // namespace cglab::raster
