// The only header that includes OpenGL. Legacy (compatibility-profile) OpenGL is the spec: labs
// call glRotatef, glMultMatrixf, glPushMatrix, glFrustum, glLightfv, glDrawPixels … directly.
// GLVND's libGL exports every entry point (KHR_debug's glPushDebugGroup included), so prototypes
// are enough; no loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#ifdef __EMSCRIPTEN__
#include "gl/web/legacy_gl.h"  // WebGL 2 has no legacy GL: the same calls, shimmed
#endif

#include <string>

#include "core/image.h"
#include "core/math/mat.h"

namespace cglab::gl {

// RAII debug group (KHR_debug), shown by apitrace and RenderDoc. Open it before an element's own
// transform calls and let it close after its geometry (docs/reference.md, "GL debug groups").
class DebugGroup {
 public:
  explicit DebugGroup(const char* name) { glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name); }
  explicit DebugGroup(const std::string& name) : DebugGroup(name.c_str()) {}
  ~DebugGroup() { glPopDebugGroup(); }
  DebugGroup(const DebugGroup&) = delete;
  DebugGroup& operator=(const DebugGroup&) = delete;
};

// glGetFloatv(GL_MODELVIEW_MATRIX / GL_PROJECTION_MATRIX) as our column-major matrix.
Mat4d current_modelview();
Mat4d current_projection();
inline void load_matrix(const Mat4d& m) {
  const Mat4f f = m.cast<float>();
  glLoadMatrixf(f.data());
}
inline void mult_matrix(const Mat4d& m) {
  const Mat4f f = m.cast<float>();
  glMultMatrixf(f.data());
}

// Reads the current framebuffer's color as an RGB image, row 0 at the top (ready for PNG).
Image read_pixels(int width, int height);

// Human-readable GL_RENDERER / GL_VERSION, for --version and error messages.
std::string renderer_description();

}  // namespace cglab::gl
