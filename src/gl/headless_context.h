// Offscreen OpenGL with no display: EGL on Mesa's surfaceless platform, a compatibility-profile
// context and a pbuffer surface (RGBA8, depth 24, stencil 8). Its pixels are bit-identical to a
// GLFW window under Xvfb on llvmpipe, so tests and `cglab shot` see what a person sees.
#pragma once

#include <memory>
#include <string>

namespace cglab::gl {

class HeadlessContext {
 public:
  // Throws cglab::Error with a one-line reason if no context can be made.
  HeadlessContext(int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace cglab::gl
