// GLFW window (see window.h).
#include "gl/window.h"

#include <GLFW/glfw3.h>
#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

#include <algorithm>
#include <cstdlib>

#include "core/error.h"

namespace cglab::gl {

namespace {

const char* key_name(int key) {
  switch (key) {
    case GLFW_KEY_ESCAPE:
      return "Escape";
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      return "Enter";
    case GLFW_KEY_TAB:
      return "Tab";
    case GLFW_KEY_BACKSPACE:
      return "Backspace";
    case GLFW_KEY_DELETE:
      return "Delete";
    case GLFW_KEY_LEFT:
      return "Left";
    case GLFW_KEY_RIGHT:
      return "Right";
    case GLFW_KEY_UP:
      return "Up";
    case GLFW_KEY_DOWN:
      return "Down";
    case GLFW_KEY_PAGE_UP:
      return "PageUp";
    case GLFW_KEY_PAGE_DOWN:
      return "PageDown";
    case GLFW_KEY_HOME:
      return "Home";
    case GLFW_KEY_END:
      return "End";
    case GLFW_KEY_F1:
      return "F1";
    case GLFW_KEY_F2:
      return "F2";
    case GLFW_KEY_F3:
      return "F3";
    case GLFW_KEY_F4:
      return "F4";
    case GLFW_KEY_F5:
      return "F5";
    case GLFW_KEY_F6:
      return "F6";
    case GLFW_KEY_F7:
      return "F7";
    case GLFW_KEY_F8:
      return "F8";
    case GLFW_KEY_F9:
      return "F9";
    case GLFW_KEY_F10:
      return "F10";
    case GLFW_KEY_F11:
      return "F11";
    case GLFW_KEY_F12:
      return "F12";
    default:
      return nullptr;  // printable keys arrive through the character callback
  }
}

}  // namespace

struct WindowCallbacks {
  static Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }
  // Window coordinates (y down, screen units) → framebuffer pixels with y up.
  static void to_framebuffer(GLFWwindow* w, double& x, double& y) {
    int ww = 1, wh = 1, fw = 1, fh = 1;
    glfwGetWindowSize(w, &ww, &wh);
    glfwGetFramebufferSize(w, &fw, &fh);
    x = x * fw / (ww > 0 ? ww : 1);
    y = (wh - y) * fh / (wh > 0 ? wh : 1);
  }
  static void key(GLFWwindow* w, int key, int, int action, int mods) {
    Window* win = self(w);
    win->shift_ = (mods & GLFW_MOD_SHIFT) != 0;
    win->ctrl_ = (mods & GLFW_MOD_CONTROL) != 0;
    if (action == GLFW_RELEASE || !win->on_key) return;
    // Ctrl+letter produces no character event, so the shell's Ctrl shortcuts come from here.
    if (win->ctrl_ && key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
      win->on_key(std::string("Ctrl+") + static_cast<char>('A' + (key - GLFW_KEY_A)));
      return;
    }
    if (const char* name = key_name(key)) win->on_key(name);
  }
  static void character(GLFWwindow* w, unsigned int codepoint) {
    Window* win = self(w);
    if (!win->on_key || codepoint >= 128) return;
    // The key tables name the space bar "Space" (a bare " " would be invisible in help and docs).
    win->on_key(codepoint == ' ' ? std::string("Space") : std::string(1, static_cast<char>(codepoint)));
  }
  static void emit(GLFWwindow* w, MouseEvent e) {
    Window* win = self(w);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    to_framebuffer(w, x, y);
    e.x = x, e.y = y, e.shift = win->shift_, e.ctrl = win->ctrl_;
    if (win->on_mouse) win->on_mouse(e);
  }
  static void button(GLFWwindow* w, int button, int action, int mods) {
    self(w)->shift_ = (mods & GLFW_MOD_SHIFT) != 0;
    self(w)->ctrl_ = (mods & GLFW_MOD_CONTROL) != 0;
    MouseEvent e;
    e.type = action == GLFW_PRESS ? MouseEvent::Type::Press : MouseEvent::Type::Release;
    e.button = button == GLFW_MOUSE_BUTTON_RIGHT ? 1 : (button == GLFW_MOUSE_BUTTON_MIDDLE ? 2 : 0);
    emit(w, e);
  }
  static void cursor(GLFWwindow* w, double, double) { emit(w, MouseEvent{}); }
  static void scroll(GLFWwindow* w, double, double dy) {
    MouseEvent e;
    e.type = MouseEvent::Type::Scroll;
    e.scroll = dy;
    emit(w, e);
  }
};

bool Window::display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

Window::Window(int width, int height, const std::string& title) {
  if (!glfwInit()) throw Error("cannot initialise GLFW (no display?)");
#ifdef __EMSCRIPTEN__
  glfwWindowHint(GLFW_ALPHA_BITS, 0);  // WebGL 2 on the page's canvas; alpha would let the page show through
#else
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);  // any version, compatibility profile: legacy GL
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
#endif
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("cannot create a window with an OpenGL compatibility context");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  // Installed before ImGui's backend, which chains to them.
  glfwSetKeyCallback(window_, WindowCallbacks::key);
  glfwSetCharCallback(window_, WindowCallbacks::character);
  glfwSetMouseButtonCallback(window_, WindowCallbacks::button);
  glfwSetCursorPosCallback(window_, WindowCallbacks::cursor);
  glfwSetScrollCallback(window_, WindowCallbacks::scroll);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::process_events(bool wait, double timeout) {
  if (wait)
    glfwWaitEventsTimeout(timeout);
  else
    glfwPollEvents();
}
void Window::swap_buffers() { glfwSwapBuffers(window_); }
std::pair<int, int> Window::framebuffer_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}
float Window::ui_scale() const {
  const auto [framebuffer_width, framebuffer_height] = framebuffer_size();
  (void)framebuffer_height;
#ifdef __EMSCRIPTEN__
  double css_width = 0, css_height = 0;
  emscripten_get_element_css_size("#canvas", &css_width, &css_height);
  return css_width > 0 ? static_cast<float>(framebuffer_width / css_width) : 1.0f;
#else
  float content_x = 1, content_y = 1;
  glfwGetWindowContentScale(window_, &content_x, &content_y);
  int window_width = 0, window_height = 0;
  glfwGetWindowSize(window_, &window_width, &window_height);
  // X11 reports the monitor's scale and leaves the framebuffer at the window's size; Wayland and
  // macOS scale the framebuffer themselves, and ImGui's points then are already scaled pixels.
  const float framebuffer_scale =
      window_width > 0 ? static_cast<float>(framebuffer_width) / static_cast<float>(window_width) : 1.0f;
  return content_x / std::max(framebuffer_scale, 1e-3f);
#endif
}

void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
double Window::time() const { return glfwGetTime(); }

}  // namespace cglab::gl
