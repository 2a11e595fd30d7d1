// The raster lab's view (Assignment 1): shows the model's simulated frame buffer
// with glDrawPixels only — zoomed with glPixelZoom so single pixels can be seen, no GL triangle is
// ever drawn — and maps window pixels to frame-buffer pixels for the model's clicks, drags and
// hover. The teaching overlay (GL lines on top; off by default so that the first frame is the
// assignment's own glDrawPixels output, `o` toggles it) shows the last triangle's edges
// L01, L12, L02, every scan line's exact intersections xL and xR and the span of pixels set
// (raster_view_overlay.cpp); the panel lists them and, in step mode, the running values
// (raster_view_panel.cpp).
#pragma once

#include "labs/lab_view.h"
#include "labs/raster/model/raster_model.h"

namespace cglab {

class RasterView final : public LabView {
 public:
  explicit RasterView(RasterModel& model) : model_(model) {}

  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;

  // Where the frame buffer's pixel (0, 0) starts in the window, and the pixel under a window point.
  struct Placement {
    int origin_x, origin_y, zoom;
    double window_x(double pixel_x) const { return origin_x + (pixel_x + 0.5) * zoom; }  // pixel center
    double window_y(double pixel_y) const { return origin_y + (pixel_y + 0.5) * zoom; }
  };
  // The zoom asked for, or the largest whole zoom at which the frame buffer still fits the window;
  // centered.
  static Placement placement(int frame_width, int frame_height, int zoom, int window_width, int window_height);

 private:
  void draw_overlay(const Placement& where, int window_width, int window_height) const;
  void step_panel() const;
  void student_panel() const;

  RasterModel& model_;
  int window_width_ = 0, window_height_ = 0;  // of the last draw, for mapping clicks
};

}  // namespace cglab
