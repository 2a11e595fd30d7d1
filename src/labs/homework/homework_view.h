// The drawing half of the homework lab: HomeworkModel's figure (src/homework/homework_figure.h,
// drawn on the CPU by Assignment 1's scan converter) rendered at exactly the view's size and shown
// with glDrawPixels, so it fills the window at any size; the drag and wheel turn and zoom the
// figure's view; the panel lists the homework's questions with their worked answers, the library's
// own text (nothing is recomputed here).
#pragma once

#include <optional>

#include "homework/homework_figure.h"
#include "labs/homework/model/homework_model.h"
#include "labs/lab_view.h"
#include "labs/orbit_drag.h"
#include "raster/frame_buffer.h"

namespace cglab {

class HomeworkView final : public LabView {
 public:
  explicit HomeworkView(HomeworkModel& model) : model_(model) {}

  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;

 private:
  // The last figure drawn, kept while neither the view's size nor what it shows changes: a still
  // window costs one glDrawPixels a frame.
  struct Cached {
    int width = 0, height = 0;
    homework::FigureOptions options;
    raster::FrameBuffer frame;
  };

  HomeworkModel& model_;
  std::optional<Cached> cached_;
  int shown_step_ = -1;  // the step the panel last opened its questions for
  OrbitDrag drag_;
};

}  // namespace cglab
