// Which mouse events of a window reach the lab's view, for both shells (the
// desktop window and the browser page): those over the view — not over the docked panel, not over
// an ImGui window — and every release, so that a drag ending over the panel still ends. A shell
// holds each frame's events until after ImGui::NewFrame(): only then does WantCaptureMouse say what
// the pointer is over now. Routed as they arrived, a click right after the pointer left the panel
// was judged by last frame's answer and lost to the view (the move and the press came in one batch).
#pragma once

#include "core/mouse_event.h"

namespace cglab {

// True when ImGui does not want the mouse and the event lies left of the panel (x < view_width).
inline bool mouse_over_view(const MouseEvent& event, bool imgui_wants_mouse, int view_width) {
  return !imgui_wants_mouse && event.x < view_width;
}

inline bool mouse_reaches_view(const MouseEvent& event, bool imgui_wants_mouse, int view_width) {
  return mouse_over_view(event, imgui_wants_mouse, view_width) || event.type == MouseEvent::Type::Release;
}

}  // namespace cglab
