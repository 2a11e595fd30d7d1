// The window's frame readout: frames per second and the work of a frame, both over the same
// frames — those of about the last second — so the two agree (1000 / fps is the mean frame time,
// of which the work is a part; one is never 53 fps beside 40 ms/frame from another window of
// frames). GL-free; the shell (app/lab_shell.h) feeds it once a frame.
#pragma once

#include <cstddef>
#include <deque>

namespace cglab {

class FrameReadout {
 public:
  // One frame done: `period_seconds` since the last one ended, `work_ms` of work in it.
  void add(double period_seconds, double work_ms);
  void clear() { frames_.clear(), period_sum_ = work_sum_ = 0; }
  // Over the frames of the last `kWindowSeconds` (at least the newest one); 0 with none.
  double fps() const;
  double frame_ms() const { return fps() > 0 ? 1000.0 / fps() : 0.0; }  // the mean frame time
  double work_ms() const;                                               // the mean work of those frames
  std::size_t frames() const { return frames_.size(); }

  static constexpr double kWindowSeconds = 1.0;

 private:
  struct Frame {
    double period_seconds, work_ms;
  };
  std::deque<Frame> frames_;  // the newest last; only what the window covers
  double period_sum_ = 0, work_sum_ = 0;
};

}  // namespace cglab
