// The mouse of an orbit-camera view (core/math/orbit.h): a left drag turns the
// camera by the pixels moved, the wheel zooms, other buttons are left to the view. One gesture
// state for the labs that have nothing else under the left button (rotations, flight, homework).
#pragma once

#include <functional>

#include "core/mouse_event.h"

namespace cglab {

class OrbitDrag {
 public:
  // `orbit(dx, dy)`: window pixels dragged since the last call (y up); `zoom(notches)`: wheel
  // notches (positive: closer, as zoom_by_scroll). Returns whether the event was the gesture's.
  bool handle(const MouseEvent& event, const std::function<void(double, double)>& orbit,
              const std::function<void(double)>& zoom) {
    switch (event.type) {
      case MouseEvent::Type::Press:
        if (event.button != 0) return false;
        dragging_ = true;
        last_x_ = event.x;
        last_y_ = event.y;
        return true;
      case MouseEvent::Type::Release:
        if (event.button != 0 || !dragging_) return false;
        dragging_ = false;
        return true;
      case MouseEvent::Type::Move:
        if (!dragging_) return false;
        orbit(event.x - last_x_, event.y - last_y_);
        last_x_ = event.x;
        last_y_ = event.y;
        return true;
      case MouseEvent::Type::Scroll:
        zoom(event.scroll);
        return true;
    }
    return false;
  }

 private:
  bool dragging_ = false;
  double last_x_ = 0, last_y_ = 0;
};

}  // namespace cglab
