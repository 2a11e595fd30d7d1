// Small GL helpers shared by all labs (see gl.h).
#include "gl/gl.h"

namespace cglab::gl {

namespace {
Mat4d read_matrix(GLenum which) {
  float m[16];
  glGetFloatv(which, m);
  Mat4d out;
  for (std::size_t i = 0; i < 16; ++i) out.c[i] = m[i];
  return out;
}
}  // namespace

Mat4d current_modelview() { return read_matrix(GL_MODELVIEW_MATRIX); }
Mat4d current_projection() { return read_matrix(GL_PROJECTION_MATRIX); }

Image read_pixels(int width, int height) {
  Image bottom_up(width, height, 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.pixels.data());
  return bottom_up.flipped_vertically();
}

std::string renderer_description() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace cglab::gl
