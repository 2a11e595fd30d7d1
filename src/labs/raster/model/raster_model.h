// The raster lab's model (Assignment 1), GL-free: the simulated frame buffer
// and its triangles (raster/canvas.h), the clicks that make them — in frame-buffer pixels, y from
// the bottom: "store three successive mouse click coordinates and call your scan conversion
// routine once three vertices have been specified" — random triangles, undo and clear, and the
// step mode (raster/scan_steps.h: the last triangle's scan conversion one scan
// line or pixel at a time, forward and back, its vertices draggable). What a press, a drag or a
// hover at a frame-buffer pixel means is decided here; the view (raster_view.h) only maps window
// pixels to frame-buffer pixels and draws.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/rng.h"
#include "exercise/raster_exercise.h"
#include "exercise/student_library.h"
#include "labs/lab_model.h"
#include "raster/canvas.h"
#include "raster/scan_steps.h"

namespace cglab {

class RasterModel final : public LabModel {
 public:
  explicit RasterModel(LabContext context);

  void update(double dt) override;
  std::string status() const override;
  void inspect(JsonWriter& json) const override;

  // Pointer input at frame-buffer pixel (x, y) (any integers: outside the frame buffer too).
  // Each returns true when it consumed the event. A left press (button 0) in step mode on a vertex
  // of the last triangle grabs it, anywhere else it is a click; a right press (1) is undo; a drag
  // moves the grabbed vertex; a release lets it go. Clicks, undo and moves go through the declared
  // actions, so they are recorded and replay exactly.
  bool press(int x, int y, int button);
  bool drag(int x, int y);
  bool release();
  // The pixel under the pointer, for the status line (outside the frame buffer: none shown).
  void hover(int x, int y);
  // The zoom the view actually shows the frame buffer at (smaller than zoom() when the window is
  // too small), for the status line; 0 before the first picture.
  void set_shown_zoom(int zoom) { shown_zoom_ = zoom; }

  const raster::Canvas& canvas() const { return canvas_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int zoom() const { return zoom_; }
  bool overlay() const { return overlay_; }
  bool step_mode() const { return step_mode_; }

  // Step mode: the steps of the last triangle (none outside step mode or without a triangle), how
  // many are done, the step last done (null before the first), and the frame buffer to show (the
  // last triangle up to the current step in step mode, else the whole frame buffer).
  const std::optional<raster::ScanSteps>& steps() const { return steps_; }
  std::size_t steps_done() const { return steps_done_; }
  const raster::ScanSteps::Step* current_step() const;
  raster::FrameBuffer shown_frame() const;

  // With a student's library (LabContext::student_library, docs/exercises.md): the view shows the
  // reference (cglab's scan conversion), the student's scan_convert_triangle, or the difference
  // (dim where they agree; red: only the rule covers the pixel, green: only the student's code,
  // yellow: the colours differ by more than one level), with a ring at the first divergence.
  enum class View { reference, student, difference };
  bool has_student() const { return student_ != nullptr; }
  View view() const { return static_cast<View>(view_); }
  // Per exercise function, whose the student view draws with and why ("yours", "cglab's: yours
  // is not implemented").
  const std::vector<std::string>& student_notes() const { return student_notes_; }
  // The first triangle, scan line and pixel where the student's code departs from the rule.
  struct Divergence {
    std::size_t triangle = 0;  // 0-based, in drawing order
    exercise::RasterDivergence at;
  };
  const std::optional<Divergence>& divergence() const { return divergence_; }
  // How many triangles the student's code drew (the others are cglab's).
  std::size_t student_compared() const { return student_compared_; }

  static constexpr int kMaxZoom = 32;

 private:
  void click(std::string_view argument);
  void move_vertex(std::string_view argument);
  void random_triangle();
  raster::Vertex vertex(int x, int y, int index) const;
  // (Re)makes steps_ when the last triangle or the frame-buffer size changed since.
  void sync_steps();
  // Turns step mode on (at step 0) if it is off, then moves to step `next(steps, done)`.
  void step(const std::function<std::size_t(const raster::ScanSteps&, std::size_t)>& next);
  // (Re)draws every triangle with the student's code when the triangles or the size changed.
  void sync_student();
  // The student's frame buffer, or the difference, with the divergence ring (view() decides).
  raster::FrameBuffer student_view_frame() const;

  int width_ = 80, height_ = 60, zoom_ = 8;  // before canvas_, which is made with this size
  raster::Canvas canvas_;
  bool overlay_ = false;
  Vec3f colors_[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Rng rng_{20060912};
  int shown_zoom_ = 0;
  int hover_x_ = 0, hover_y_ = 0;
  bool hovering_ = false;
  std::optional<std::size_t> dragged_vertex_;  // step mode: the last triangle's vertex being dragged
  bool step_mode_ = false;
  std::size_t steps_done_ = 0;
  std::optional<raster::ScanSteps> steps_;
  std::optional<raster::Triangle> stepped_triangle_;  // what steps_ was made for, and at which size
  std::size_t stepped_count_ = 0;
  int stepped_width_ = 0, stepped_height_ = 0;
  std::unique_ptr<exercise::StudentLibrary> student_;
  int view_ = int(View::student);
  std::vector<std::string> student_notes_;
  std::optional<Divergence> divergence_;
  std::size_t student_compared_ = 0;
  std::string student_broken_;                       // non-empty once the student's code crashed or hung: why
  std::vector<raster::Triangle> student_triangles_;  // what the student frame was drawn for
  int student_width_ = 0, student_height_ = 0;
  std::optional<raster::FrameBuffer> student_frame_;
  std::vector<char> student_covered_, reference_covered_;
};

}  // namespace cglab
