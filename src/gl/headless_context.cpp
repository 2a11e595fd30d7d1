// EGL surfaceless + pbuffer context (see headless_context.h).
#include "gl/headless_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "core/error.h"
#include "gl/gl.h"

namespace cglab::gl {

struct HeadlessContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

namespace {
std::string egl_error(const char* what) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " (EGL error 0x%04x)", eglGetError());
  return std::string("headless OpenGL: ") + what + buffer;
}
}  // namespace

HeadlessContext::HeadlessContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display)
    throw Error("headless OpenGL: eglGetPlatformDisplayEXT is not available (install Mesa's libegl1-mesa)");
  impl_->display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (impl_->display == EGL_NO_DISPLAY) throw Error(egl_error("no surfaceless Mesa display"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(impl_->display, &major, &minor)) throw Error(egl_error("eglInitialize failed"));
  if (!eglBindAPI(EGL_OPENGL_API)) throw Error(egl_error("desktop OpenGL is not available through EGL"));
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_STENCIL_SIZE,
                                      8,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(impl_->display, config_attributes, &config, 1, &count) || count < 1)
    throw Error(egl_error("no RGBA8/depth24/stencil8 pbuffer config"));
  const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  impl_->surface = eglCreatePbufferSurface(impl_->display, config, surface_attributes);
  if (impl_->surface == EGL_NO_SURFACE) throw Error(egl_error("cannot create a pbuffer surface"));
  const EGLint context_attributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                       EGL_NONE};
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, context_attributes);
  if (impl_->context == EGL_NO_CONTEXT) throw Error(egl_error("cannot create a compatibility-profile context"));
  make_current();
  glViewport(0, 0, width, height);
}

void HeadlessContext::make_current() {
  if (!eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context))
    throw Error(egl_error("eglMakeCurrent failed"));
}

HeadlessContext::~HeadlessContext() {
  if (impl_->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
  if (impl_->surface != EGL_NO_SURFACE) eglDestroySurface(impl_->display, impl_->surface);
  // No eglTerminate: Mesa leaks a few hundred bytes of its own inside it (seen under LeakSanitizer),
  // and the display is reference-counted by EGL anyway; process exit reclaims it.
}

}  // namespace cglab::gl
