// A desktop window with a legacy (compatibility-profile) OpenGL context: GLFW, double buffered,
// depth 24, stencil 8, vsync, resizable. Input arrives already translated into cglab's terms —
// key names as Action::key spells them and MouseEvent — so nothing above gl/ sees GLFW.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "core/mouse_event.h"

struct GLFWwindow;

namespace cglab::gl {

class Window {
 public:
  // True when an X11 or Wayland display is there to open a window on.
  static bool display_available();
  // Throws cglab::Error with a one-line reason if the window or context cannot be made.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* native_handle() const { return window_; }
  bool should_close() const;
  void request_close();
  // Waits up to timeout seconds for input when `wait` (idle labs cost no CPU), else just polls.
  void process_events(bool wait, double timeout = 0.25);
  void swap_buffers();
  std::pair<int, int> framebuffer_size() const;
  // How much larger than at 96 dpi the UI's text must be drawn, in framebuffer pixels: the
  // monitor's content scale (glfwGetWindowContentScale; on the page, the canvas's pixels per CSS
  // pixel, which is the devicePixelRatio when the page sizes its canvas for it) over what the
  // framebuffer already scales by. 1 on an ordinary monitor.
  float ui_scale() const;
  void set_title(const std::string& title);
  double time() const;

  // A key press: a named key ("Escape", "F1", "Left", …) or a typed character ("x", "X", "+", "?").
  std::function<void(const std::string& key)> on_key;
  std::function<void(const MouseEvent& event)> on_mouse;

 private:
  GLFWwindow* window_ = nullptr;
  bool shift_ = false, ctrl_ = false;
  friend struct WindowCallbacks;
};

}  // namespace cglab::gl
