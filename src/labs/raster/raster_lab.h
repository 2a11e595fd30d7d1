// Lab 1 (Assignment 1): scan conversion into a simulated frame buffer. Three clicks give a
// triangle's vertices; raster/ scan-converts it, smoothly shaded, into a frame buffer that is shown
// with glDrawPixels only (zoomed with glPixelZoom so single pixels can be seen) — no GL triangle
// is ever drawn. A teaching overlay (GL lines on top; off by default so that the first frame is the
// assignment's own glDrawPixels output, `o` toggles it — issue 17) shows, for the last triangle,
// its edges L01, L12, L02, every scan line's exact intersections xL and xR, and the span of pixels set.
// Step mode (issue 18 item 1) replays the last triangle's scan conversion one scan line or one
// pixel at a time, forward and back (raster/scan_steps.h), with the running values in the panel.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/rng.h"
#include "labs/lab.h"
#include "raster/canvas.h"
#include "raster/scan_steps.h"

namespace cglab {

class RasterLab final : public Lab {
 public:
  RasterLab();

  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  std::string status() const override;

 private:
  // Where the frame buffer's pixel (0, 0) starts in the window, and the pixel under a window point.
  struct Placement {
    int origin_x, origin_y, zoom;
    double window_x(double pixel_x) const { return origin_x + (pixel_x + 0.5) * zoom; }  // pixel center
    double window_y(double pixel_y) const { return origin_y + (pixel_y + 0.5) * zoom; }
  };
  Placement placement(int window_width, int window_height) const;

  void click(std::string_view argument);
  void move_vertex(std::string_view argument);
  void random_triangle();
  raster::Vertex vertex(int x, int y, int index) const;
  void draw_overlay(const Placement& where, int window_width, int window_height) const;
  void step_panel() const;

  // Step mode: (re)makes steps_ when the last triangle or the frame-buffer size changed since.
  void sync_steps();
  // Turns step mode on (at step 0) if it is off, then moves to step `next(steps, done)`.
  void step(const std::function<std::size_t(const raster::ScanSteps&, std::size_t)>& next);
  // The step last done (null before the first or outside step mode).
  const raster::ScanSteps::Step* current_step() const;

  int width_ = 80, height_ = 60, zoom_ = 8;  // before canvas_, which is made with this size
  raster::Canvas canvas_;
  bool overlay_ = false;
  Vec3f colors_[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Rng rng_{20060912};
  int window_width_ = 0, window_height_ = 0;  // of the last draw, for mapping clicks
  int hover_x_ = 0, hover_y_ = 0;
  bool hovering_ = false;
  std::optional<std::size_t> dragged_vertex_;  // step mode: the last triangle's vertex being dragged
  bool step_mode_ = false;
  std::size_t steps_done_ = 0;
  std::optional<raster::ScanSteps> steps_;
  std::optional<raster::Triangle> stepped_triangle_;  // what steps_ was made for, and at which size
  std::size_t stepped_count_ = 0;
  int stepped_width_ = 0, stepped_height_ = 0;
};

std::unique_ptr<Lab> make_raster_lab(const LabContext& context);

}  // namespace cglab
