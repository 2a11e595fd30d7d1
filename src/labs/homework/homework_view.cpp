// See homework_view.h. The figure through glDrawPixels and the mouse; the panel is in
// homework_view_panel.cpp.
#include "labs/homework/homework_view.h"

#include "gl/gl.h"

namespace cglab {

void HomeworkView::draw(int width, int height) {
  const raster::Rgb8 background = homework::kBackground;
  glClearColor(background[0] / 255.f, background[1] / 255.f, background[2] / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // A view smaller than the figure's least size (a tiny window beside the panel) stays blank.
  if (width < homework::kFigureMinWidth || height < homework::kFigureMinHeight) return;
  const homework::FigureOptions options = model_.figure_options();
  if (!cached_ || cached_->width != width || cached_->height != height || !(cached_->options == options))
    cached_.emplace(Cached{width, height, options, model_.figure(width, height)});
  gl::DebugGroup group("figure");  // the glDrawPixels of the figure
  glWindowPos2i(0, 0);
  glPixelZoom(1.f, 1.f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glDrawPixels(width, height, GL_RGB, GL_UNSIGNED_BYTE, cached_->frame.data());
}

bool HomeworkView::mouse(const MouseEvent& event) {
  return drag_.handle(
      event, [this](double dx, double dy) { model_.orbit(dx, dy); }, [this](double notches) { model_.zoom(notches); });
}

}  // namespace cglab
