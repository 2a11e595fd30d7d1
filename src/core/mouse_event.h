// Mouse input as the labs see it, independent of the window system (GLFW now, a browser later).
#pragma once

namespace cglab {

// Positions in framebuffer pixels with y from the bottom (as glDrawPixels and glViewport).
struct MouseEvent {
  enum class Type { Press, Release, Move, Scroll };
  Type type = Type::Move;
  double x = 0, y = 0;
  int button = 0;  // 0 left, 1 right, 2 middle
  double scroll = 0;
  bool shift = false, ctrl = false;
};

}  // namespace cglab
