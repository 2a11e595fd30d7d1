// The stencil-buffer view: after the frame is drawn, the stencil buffer read back
// with glReadPixels(GL_STENCIL_INDEX), each value turned into a color (FlightView::stencil_color),
// and drawn with glDrawPixels over the whole view or, scaled down, in its bottom-left corner — so
// the ground's 1s and the shadows' 2s the stencil test works with are seen directly.
#include <algorithm>
#include <vector>

#include "gl/draw.h"
#include "gl/gl.h"
#include "labs/flight/flight_view.h"

namespace cglab {

Vec3f FlightView::stencil_color(unsigned value) {
  switch (value) {
    case 0:
      return {0.08f, 0.08f, 0.12f};
    case 1:
      return {0.25f, 0.65f, 0.35f};
    case 2:
      return {0.98f, 0.62f, 0.12f};
    default:
      return {0.95f, 0.15f, 0.15f};
  }
}

void FlightView::draw_stencil_view(int width, int height) {
  std::vector<unsigned char> stencil(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  // Corner: every third pixel, a third of the view's size; full: every pixel.
  const int step = model_.stencil_view() == FlightModel::kStencilFull ? 1 : 3;
  const int w = std::max(1, width / step), h = std::max(1, height / step);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec3f c = stencil_color(stencil[static_cast<std::size_t>(y * step) * static_cast<std::size_t>(width) +
                                            static_cast<std::size_t>(x * step)]);
      unsigned char* out =
          &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3];
      out[0] = static_cast<unsigned char>(c.x * 255 + 0.5f);
      out[1] = static_cast<unsigned char>(c.y * 255 + 0.5f);
      out[2] = static_cast<unsigned char>(c.z * 255 + 0.5f);
    }
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_PIXEL_MODE_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  {
    const gl::PixelProjection pixels(width, height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelZoom(1, 1);
    glRasterPos2i(0, 0);
    glDrawPixels(w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  }
  glPopAttrib();
  glPopClientAttrib();
}

}  // namespace cglab
