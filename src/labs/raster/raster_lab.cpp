// See raster_lab.h. Controls, mouse input and the glDrawPixels of the frame buffer; the overlay is
// in raster_lab_overlay.cpp, the panel in raster_lab_panel.cpp.
#include "labs/raster/raster_lab.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/text_input.h"
#include "gl/gl.h"

namespace cglab {

namespace {
constexpr int kMaxZoom = 32;
}  // namespace

RasterLab::RasterLab() : canvas_(width_, height_) {
  controls_.action_with_argument("click", "X,Y",
                                 "a vertex at frame-buffer pixel (X, Y), y from the bottom (what a mouse click does); "
                                 "the third makes the triangle",
                                 [this](std::string_view argument) { click(argument); });
  controls_.action_with_argument("move", "K,X,Y",
                                 "vertex K (0-2, click order) of the last triangle to pixel (X, Y), its color kept "
                                 "(what dragging a vertex does in step mode)",
                                 [this](std::string_view argument) { move_vertex(argument); });
  controls_.action("clear", "c", "erase every triangle and pending click", [this] { canvas_.clear(); });
  controls_.action("undo", "u", "take back the pending clicks, or else the last triangle", [this] { canvas_.undo(); });
  controls_.action("random", "r", "a triangle with random vertices inside the frame buffer", [this] { random_triangle(); });
  controls_.action("zoom-in", "+", "twice the pixel zoom", [this] { zoom_ = std::min(kMaxZoom, zoom_ * 2); });
  controls_.action("zoom-out", "-", "half the pixel zoom", [this] { zoom_ = std::max(1, zoom_ / 2); });
  controls_.action("overlay", "o", "teaching overlay on/off", [this] { overlay_ = !overlay_; });
  controls_.mouse("left click", "a vertex at the frame-buffer pixel under the cursor; the third makes the triangle");
  controls_.mouse("right click", "undo: the pending clicks, or else the last triangle");
  controls_.mouse("left-drag a vertex (step mode)", "move that vertex of the last triangle");
  controls_.mouse("hover", "the status line shows the frame-buffer pixel and its value");
  controls_.action("step", "s", "step mode on/off: the last triangle's scan conversion one scan line or pixel at a time",
                   [this] { step_mode_ = !step_mode_, steps_done_ = 0; });
  using raster::ScanSteps;
  controls_.action("step.pixel+", "Right", "step mode: the next step (a scan line's values, then each pixel of its span)",
                   [this] { step([](const ScanSteps&, std::size_t done) { return done + 1; }); });
  controls_.action("step.pixel-", "Left", "step mode: one step back",
                   [this] { step([](const ScanSteps&, std::size_t done) { return done > 0 ? done - 1 : 0; }); });
  controls_.action("step.line+", "Up", "step mode: to the end of the scan line (of the next one at a line's end)",
                   [this] { step([](const ScanSteps& s, std::size_t done) { return s.next_line_step(done); }); });
  controls_.action("step.line-", "Down", "step mode: back to before the scan line (the previous one at a line's end)",
                   [this] { step([](const ScanSteps& s, std::size_t done) { return s.line_step_before(done); }); });
  controls_.action("step.start", "Home", "step mode: back to the first step",
                   [this] { step([](const ScanSteps&, std::size_t) { return std::size_t(0); }); });
  controls_.action("step.end", "End", "step mode: to the last step (the whole triangle)",
                   [this] { step([](const ScanSteps& s, std::size_t) { return s.steps().size(); }); });
  auto resize = [this] { canvas_.resize(width_, height_); };
  controls_.integer("width", &width_, 2, 1024, "frame-buffer width in pixels (independent of the window)").changed(resize);
  controls_.integer("height", &height_, 2, 1024, "frame-buffer height in pixels").changed(resize);
  controls_.integer("zoom", &zoom_, 1, kMaxZoom, "window pixels per frame-buffer pixel (glPixelZoom)");
  controls_.boolean("overlay", &overlay_, "GL lines over the frame buffer (off by default: the assignment draws with glDrawPixels only): the border, the last triangle's edges, scan lines, xL/xR and spans");
  for (int k = 0; k < 3; ++k)
    controls_.color("color" + std::to_string(k), &colors_[k],
                    "color of vertex " + std::to_string(k) + " (click order) for the triangles made from now on");
}

raster::Vertex RasterLab::vertex(int x, int y, int index) const {
  const Vec3f& c = colors_[index];
  return {x, y, Vec3d(c.x * 255.0, c.y * 255.0, c.z * 255.0)};
}

void RasterLab::click(std::string_view argument) {
  const auto parts = split_tokens(argument, ',');
  std::optional<long long> x, y;
  if (parts.size() == 2) {
    x = parse_integer(parts[0], -raster::kMaxCoordinate, raster::kMaxCoordinate);
    y = parse_integer(parts[1], -raster::kMaxCoordinate, raster::kMaxCoordinate);
  }
  if (!x || !y)
    throw Error("click expects X,Y: two integers within +-" + std::to_string(raster::kMaxCoordinate) + ", not '" +
                std::string(argument) + "'");
  canvas_.click(vertex(int(*x), int(*y), int(canvas_.pending().size())));
}

void RasterLab::move_vertex(std::string_view argument) {
  const auto parts = split_tokens(argument, ',');
  std::optional<long long> k, x, y;
  if (parts.size() == 3) {
    k = parse_integer(parts[0], 0, 2);
    x = parse_integer(parts[1], -raster::kMaxCoordinate, raster::kMaxCoordinate);
    y = parse_integer(parts[2], -raster::kMaxCoordinate, raster::kMaxCoordinate);
  }
  if (!k || !x || !y)
    throw Error("move expects K,X,Y: a vertex 0-2 and two integers within +-" + std::to_string(raster::kMaxCoordinate) +
                ", not '" + std::string(argument) + "'");
  if (!canvas_.move_last_vertex(std::size_t(*k), int(*x), int(*y))) throw Error("move: there is no triangle yet");
}

void RasterLab::random_triangle() {
  raster::Triangle t;
  for (int k = 0; k < 3; ++k)
    t[std::size_t(k)] = vertex(int(rng_.integer(0, width_ - 1)), int(rng_.integer(0, height_ - 1)), k);
  canvas_.add(t);
}

void RasterLab::sync_steps() {
  if (!step_mode_ || canvas_.triangles().empty()) {
    steps_.reset();
    stepped_triangle_.reset();
    return;
  }
  const raster::Triangle& last = canvas_.triangles().back();
  const auto same_vertex = [](const raster::Vertex& a, const raster::Vertex& b) {
    return a.x == b.x && a.y == b.y && a.color.x == b.color.x && a.color.y == b.color.y && a.color.z == b.color.z;
  };
  const bool unchanged = steps_ && stepped_triangle_ && stepped_count_ == canvas_.triangles().size() &&
                         stepped_width_ == canvas_.frame().width() && stepped_height_ == canvas_.frame().height() &&
                         same_vertex((*stepped_triangle_)[0], last[0]) && same_vertex((*stepped_triangle_)[1], last[1]) &&
                         same_vertex((*stepped_triangle_)[2], last[2]);
  if (unchanged) return;
  // A dragged vertex keeps the number of scan lines reached (their lines then complete); a new
  // triangle or frame-buffer size starts at step 0.
  const bool moved = steps_ && stepped_count_ == canvas_.triangles().size() && stepped_width_ == canvas_.frame().width() &&
                     stepped_height_ == canvas_.frame().height();
  std::size_t lines_reached = 0;
  if (moved)
    for (std::size_t k = 0; k < steps_done_; ++k) lines_reached += steps_->steps()[k].x == raster::ScanSteps::kLineStart;
  steps_.emplace(canvas_.frame_before_last(), last);
  stepped_triangle_ = last;
  stepped_count_ = canvas_.triangles().size();
  stepped_width_ = canvas_.frame().width();
  stepped_height_ = canvas_.frame().height();
  steps_done_ = 0;
  for (std::size_t line = 0; line < lines_reached; ++line) steps_done_ = steps_->next_line_step(steps_done_);
}

void RasterLab::step(const std::function<std::size_t(const raster::ScanSteps&, std::size_t)>& next) {
  if (!step_mode_) step_mode_ = true, steps_done_ = 0;
  sync_steps();
  if (steps_) steps_done_ = std::min(next(*steps_, steps_done_), steps_->steps().size());
}

const raster::ScanSteps::Step* RasterLab::current_step() const {
  if (!step_mode_ || !steps_ || steps_done_ == 0) return nullptr;
  return &steps_->steps()[steps_done_ - 1];
}

RasterLab::Placement RasterLab::placement(int window_width, int window_height) const {
  // The zoom asked for, or the largest whole zoom at which the frame buffer still fits the window
  // (a small window shows the whole frame buffer, not a cropped middle); centered. Only a frame
  // buffer larger than the window at zoom 1 is cropped, keeping its center in view.
  const int fit = std::max(1, std::min(window_width / std::max(1, width_), window_height / std::max(1, height_)));
  const int zoom = std::min(zoom_, fit);
  return {(window_width - width_ * zoom) / 2, (window_height - height_ * zoom) / 2, zoom};
}

void RasterLab::draw(int width, int height) {
  window_width_ = width;
  window_height_ = height;
  glClearColor(0.16f, 0.17f, 0.19f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Placement where = placement(width, height);
  sync_steps();
  std::optional<raster::FrameBuffer> stepped;
  if (steps_) stepped = steps_->frame_after(steps_done_);
  const raster::FrameBuffer& frame = stepped ? *stepped : canvas_.frame();
  {
    gl::DebugGroup group("framebuffer");
    // glWindowPos keeps the raster position valid even when the origin is off-screen.
    glWindowPos2i(where.origin_x, where.origin_y);
    glPixelZoom(float(where.zoom), float(where.zoom));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(frame.width(), frame.height(), GL_RGB, GL_UNSIGNED_BYTE, frame.data());
    glPixelZoom(1.f, 1.f);
  }
  draw_overlay(where, width, height);
}

bool RasterLab::mouse(const MouseEvent& event) {
  if (event.type == MouseEvent::Type::Release && dragged_vertex_) {
    dragged_vertex_.reset();
    return true;
  }
  if (event.type != MouseEvent::Type::Press && event.type != MouseEvent::Type::Move) return false;
  const Placement where = placement(window_width_, window_height_);
  // Window pixels (y from the bottom, as the app delivers them) to the frame-buffer pixel under them.
  const int x = int(std::floor((event.x - where.origin_x) / where.zoom));
  const int y = int(std::floor((event.y - where.origin_y) / where.zoom));
  hover_x_ = x, hover_y_ = y;
  hovering_ = x >= 0 && y >= 0 && x < width_ && y < height_;
  if (event.type == MouseEvent::Type::Move) {
    if (!dragged_vertex_ || canvas_.triangles().empty()) return false;
    const raster::Vertex& v = canvas_.triangles().back()[*dragged_vertex_];
    if (v.x != x || v.y != y)  // through the declared action, so the drag is recorded and replays
      controls_.invoke("move:" + std::to_string(*dragged_vertex_) + "," + std::to_string(x) + "," + std::to_string(y));
    return true;
  }
  // In step mode a press on a vertex of the last triangle grabs it instead of adding a click.
  if (event.button == 0 && step_mode_ && !canvas_.triangles().empty() && canvas_.pending().empty()) {
    const raster::Triangle& t = canvas_.triangles().back();
    for (std::size_t k = 0; k < 3; ++k)
      if (t[k].x == x && t[k].y == y) {
        dragged_vertex_ = k;
        return true;
      }
  }
  if (event.button == 1) {
    controls_.invoke("undo");
    return true;
  }
  if (event.button != 0) return false;
  // Through the declared action, so the click is recorded and replays exactly.
  controls_.invoke("click:" + std::to_string(x) + "," + std::to_string(y));
  return true;
}

std::string RasterLab::status() const {
  std::string s = std::to_string(canvas_.triangles().size()) + " triangles, next click is vertex " +
                  std::to_string(canvas_.pending().size()) + " of 0-2; frame buffer " + std::to_string(width_) + "x" +
                  std::to_string(height_) + " at zoom " + std::to_string(zoom_);
  if (const int shown = placement(window_width_, window_height_).zoom; window_width_ > 0 && shown != zoom_)
    s += " (" + std::to_string(shown) + " to fit the window)";
  if (step_mode_) {
    s += steps_ ? "; step " + std::to_string(steps_done_) + " of " + std::to_string(steps_->steps().size())
                : std::string("; step mode: no triangle yet");
  }
  if (hovering_ && hover_x_ < canvas_.frame().width() && hover_y_ < canvas_.frame().height()) {
    const raster::Rgb8 p = canvas_.frame().pixel(hover_x_, hover_y_);
    char text[64];
    std::snprintf(text, sizeof text, "; pixel (%d, %d) = %d %d %d", hover_x_, hover_y_, p[0], p[1], p[2]);
    s += text;
  }
  return s;
}

std::unique_ptr<Lab> make_raster_lab(const LabContext& /*context*/) { return std::make_unique<RasterLab>(); }

}  // namespace cglab
