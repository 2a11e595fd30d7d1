// See raster_view.h. The glDrawPixels of the frame buffer and the window-to-frame-buffer mapping
// of the mouse; the overlay is in raster_view_overlay.cpp, the panel in raster_view_panel.cpp.
#include "labs/raster/raster_view.h"

#include <algorithm>
#include <cmath>

#include "gl/gl.h"

namespace cglab {

RasterView::Placement RasterView::placement(int frame_width, int frame_height, int zoom, int window_width,
                                            int window_height) {
  // A small window shows the whole frame buffer, not a cropped middle. Only a frame buffer larger
  // than the window at zoom 1 is cropped, keeping its center in view.
  const int fit =
      std::max(1, std::min(window_width / std::max(1, frame_width), window_height / std::max(1, frame_height)));
  const int shown = std::min(zoom, fit);
  return {(window_width - frame_width * shown) / 2, (window_height - frame_height * shown) / 2, shown};
}

void RasterView::draw(int width, int height) {
  window_width_ = width;
  window_height_ = height;
  glClearColor(0.16f, 0.17f, 0.19f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Placement where = placement(model_.width(), model_.height(), model_.zoom(), width, height);
  model_.set_shown_zoom(where.zoom);
  const raster::FrameBuffer frame = model_.shown_frame();
  {
    gl::DebugGroup group("framebuffer");
    // glWindowPos keeps the raster position valid even when the origin is off-screen.
    glWindowPos2i(where.origin_x, where.origin_y);
    glPixelZoom(float(where.zoom), float(where.zoom));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(frame.width(), frame.height(), GL_RGB, GL_UNSIGNED_BYTE, frame.data());
    glPixelZoom(1.f, 1.f);
  }
  draw_overlay(where, width, height);
}

bool RasterView::mouse(const MouseEvent& event) {
  if (event.type == MouseEvent::Type::Release) return model_.release();
  if (event.type != MouseEvent::Type::Press && event.type != MouseEvent::Type::Move) return false;
  const Placement where = placement(model_.width(), model_.height(), model_.zoom(), window_width_, window_height_);
  // Window pixels (y from the bottom, as the app delivers them) to the frame-buffer pixel under them.
  const int x = int(std::floor((event.x - where.origin_x) / where.zoom));
  const int y = int(std::floor((event.y - where.origin_y) / where.zoom));
  model_.hover(x, y);
  if (event.type == MouseEvent::Type::Move) return model_.drag(x, y);
  return model_.press(x, y, event.button);
}

}  // namespace cglab
