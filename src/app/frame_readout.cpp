// See frame_readout.h.
#include "app/frame_readout.h"

namespace cglab {

void FrameReadout::add(double period_seconds, double work_ms) {
  const Frame frame{period_seconds > 0 ? period_seconds : 0.0, work_ms};
  frames_.push_back(frame);
  period_sum_ += frame.period_seconds, work_sum_ += frame.work_ms;
  // The oldest frames leave once the newer ones cover the window on their own.
  while (frames_.size() > 1 && period_sum_ - frames_.front().period_seconds >= kWindowSeconds) {
    period_sum_ -= frames_.front().period_seconds, work_sum_ -= frames_.front().work_ms;
    frames_.pop_front();
  }
}

double FrameReadout::fps() const { return period_sum_ > 0 ? static_cast<double>(frames_.size()) / period_sum_ : 0.0; }

double FrameReadout::work_ms() const { return frames_.empty() ? 0.0 : work_sum_ / static_cast<double>(frames_.size()); }

}  // namespace cglab
