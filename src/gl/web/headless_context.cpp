// gl::HeadlessContext in the browser (gl/headless_context.h): a WebGL 2 context on the
// page's canvas, sized to the shot, RGB with depth 24 and stencil 8 like the desktop's pbuffer and
// no antialiasing, so `index.html?...&shot=1` renders what `cglab shot` renders.
#include "gl/headless_context.h"

#include <emscripten/html5.h>

#include "core/error.h"

namespace cglab::gl {

struct HeadlessContext::Impl {
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
};

HeadlessContext::HeadlessContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  emscripten_set_canvas_element_size("#canvas", width, height);
  EmscriptenWebGLContextAttributes attributes;
  emscripten_webgl_init_context_attributes(&attributes);
  attributes.alpha = EM_FALSE;
  attributes.depth = EM_TRUE;
  attributes.stencil = EM_TRUE;
  attributes.antialias = EM_FALSE;
  attributes.preserveDrawingBuffer = EM_TRUE;  // the shot stays on the canvas for the screenshot
  attributes.majorVersion = 2;
  impl_->context = emscripten_webgl_create_context("#canvas", &attributes);
  if (impl_->context <= 0) throw Error("cannot create a WebGL 2 context on the page's canvas");
  make_current();
}

HeadlessContext::~HeadlessContext() = default;  // the page keeps showing the last frame

void HeadlessContext::make_current() { emscripten_webgl_make_context_current(impl_->context); }

}  // namespace cglab::gl
