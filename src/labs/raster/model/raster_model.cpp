// See raster_model.h: the raster lab's controls, clicks, step mode, status line and dump.
#include "labs/raster/model/raster_model.h"

#include <algorithm>
#include <cstdio>

#include "core/counted.h"
#include "core/error.h"
#include "core/text_input.h"

namespace cglab {

namespace {

bool same_vertex(const raster::Vertex& a, const raster::Vertex& b) {
  return a.x == b.x && a.y == b.y && a.color.x == b.color.x && a.color.y == b.color.y && a.color.z == b.color.z;
}

}  // namespace

RasterModel::RasterModel(LabContext context) : LabModel(std::move(context)), canvas_(width_, height_) {
  // Every action that changes the triangles or the step mode brings the steps up to date at once,
  // so that what the model reports never lags behind what was done.
  const auto synced = [this](std::function<void()> change) {
    return [this, change = std::move(change)] {
      change();
      sync_steps();
    };
  };
  controls_.action_with_argument("click", "X,Y",
                                 "a vertex at frame-buffer pixel (X, Y), y from the bottom (what a mouse click does); "
                                 "the third makes the triangle",
                                 [this](std::string_view argument) { click(argument), sync_steps(); });
  controls_.action_with_argument("move", "K,X,Y",
                                 "vertex K (0-2, click order) of the last triangle to pixel (X, Y), its color kept "
                                 "(what dragging a vertex does in step mode)",
                                 [this](std::string_view argument) { move_vertex(argument), sync_steps(); });
  controls_.action("clear", "c", "erase every triangle and pending click", synced([this] { canvas_.clear(); }));
  controls_.action("undo", "u", "take back the pending clicks, or else the last triangle",
                   synced([this] { canvas_.undo(); }));
  controls_.action("random", "r", "a triangle with random vertices inside the frame buffer",
                   synced([this] { random_triangle(); }));
  controls_.action("zoom-in", "+", "twice the pixel zoom", [this] { zoom_ = std::min(kMaxZoom, zoom_ * 2); });
  controls_.action("zoom-out", "-", "half the pixel zoom", [this] { zoom_ = std::max(1, zoom_ / 2); });
  controls_.action("overlay", "o", "teaching overlay on/off", [this] { overlay_ = !overlay_; });
  controls_.mouse("left click", "a vertex at the frame-buffer pixel under the cursor; the third makes the triangle");
  controls_.mouse("right click", "undo: the pending clicks, or else the last triangle");
  controls_.mouse("left-drag a vertex (step mode)", "move that vertex of the last triangle");
  controls_.mouse("hover", "the status line shows the frame-buffer pixel and its value");
  controls_.action("step", "s",
                   "step mode on/off: the last triangle's scan conversion one scan line or pixel at a time",
                   synced([this] { step_mode_ = !step_mode_, steps_done_ = 0; }));
  using raster::ScanSteps;
  controls_.action("step.pixel+", "Right",
                   "step mode: the next step (a scan line's values, then each pixel of its span)",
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
  const auto resize = synced([this] { canvas_.resize(width_, height_); });
  controls_.integer("width", &width_, 2, 1024, "frame-buffer width in pixels (independent of the window)")
      .changed(resize);
  controls_.integer("height", &height_, 2, 1024, "frame-buffer height in pixels").changed(resize);
  controls_.integer("zoom", &zoom_, 1, kMaxZoom, "window pixels per frame-buffer pixel (glPixelZoom)");
  controls_.boolean("overlay", &overlay_,
                    "GL lines over the frame buffer (off by default: the assignment draws with glDrawPixels only): the "
                    "border, the last triangle's edges, scan lines, xL/xR and spans");
  for (int k = 0; k < 3; ++k)
    controls_.color("color" + std::to_string(k), &colors_[k],
                    "color of vertex " + std::to_string(k) + " (click order) for the triangles made from now on");
  if (!this->context().student_library.empty()) {
    student_ = std::make_unique<exercise::StudentLibrary>(exercise::StudentOptions{
        exercise::Lab::raster, this->context().student_library, this->context().student_runner, 1024});
    controls_.choice("view", &view_, {"reference", "student", "difference"},
                     "with --student: cglab's scan conversion, the student's, or where they differ (red: only the "
                     "rule covers a pixel, green: only the student's code, yellow: colours differ; the ring marks "
                     "the first divergence)");
    sync_student();
  }
}

raster::Vertex RasterModel::vertex(int x, int y, int index) const {
  const Vec3f& c = colors_[index];
  return {x, y, Vec3d(c.x * 255.0, c.y * 255.0, c.z * 255.0)};
}

void RasterModel::click(std::string_view argument) {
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

void RasterModel::move_vertex(std::string_view argument) {
  const auto parts = split_tokens(argument, ',');
  std::optional<long long> k, x, y;
  if (parts.size() == 3) {
    k = parse_integer(parts[0], 0, 2);
    x = parse_integer(parts[1], -raster::kMaxCoordinate, raster::kMaxCoordinate);
    y = parse_integer(parts[2], -raster::kMaxCoordinate, raster::kMaxCoordinate);
  }
  if (!k || !x || !y)
    throw Error("move expects K,X,Y: a vertex 0-2 and two integers within +-" + std::to_string(raster::kMaxCoordinate) +
                ", not " + quote_token(std::string(argument)));
  if (!canvas_.move_last_vertex(std::size_t(*k), int(*x), int(*y))) throw Error("move: there is no triangle yet");
}

void RasterModel::random_triangle() {
  raster::Triangle t;
  for (int k = 0; k < 3; ++k) {
    // y, then x, in two statements: the order of a call's arguments is unspecified (g++ and clang,
    // so the desktop and the browser, drew different triangles from the same seed).
    const int y = int(rng_.integer(0, height_ - 1));
    const int x = int(rng_.integer(0, width_ - 1));
    t[std::size_t(k)] = vertex(x, y, k);
  }
  canvas_.add(t);
}

void RasterModel::update(double /*dt*/) { sync_steps(); }

void RasterModel::sync_steps() {
  sync_student();
  if (!step_mode_ || canvas_.triangles().empty()) {
    steps_.reset();
    stepped_triangle_.reset();
    return;
  }
  const raster::Triangle& last = canvas_.triangles().back();
  const bool same_frame = steps_ && stepped_count_ == canvas_.triangles().size() &&
                          stepped_width_ == canvas_.frame().width() && stepped_height_ == canvas_.frame().height();
  if (same_frame && stepped_triangle_ && same_vertex((*stepped_triangle_)[0], last[0]) &&
      same_vertex((*stepped_triangle_)[1], last[1]) && same_vertex((*stepped_triangle_)[2], last[2]))
    return;
  // A dragged vertex keeps the number of scan lines reached (their lines then complete); a new
  // triangle or frame-buffer size starts at step 0.
  std::size_t lines_reached = 0;
  if (same_frame)
    for (std::size_t k = 0; k < steps_done_; ++k)
      lines_reached += steps_->steps()[k].x == raster::ScanSteps::kLineStart;
  steps_.emplace(canvas_.frame_before_last(), last);
  stepped_triangle_ = last;
  stepped_count_ = canvas_.triangles().size();
  stepped_width_ = canvas_.frame().width();
  stepped_height_ = canvas_.frame().height();
  steps_done_ = 0;
  for (std::size_t line = 0; line < lines_reached; ++line) steps_done_ = steps_->next_line_step(steps_done_);
}

void RasterModel::step(const std::function<std::size_t(const raster::ScanSteps&, std::size_t)>& next) {
  if (!step_mode_) step_mode_ = true, steps_done_ = 0;
  sync_steps();
  if (steps_) steps_done_ = std::min(next(*steps_, steps_done_), steps_->steps().size());
}

const raster::ScanSteps::Step* RasterModel::current_step() const {
  if (!step_mode_ || !steps_ || steps_done_ == 0) return nullptr;
  return &steps_->steps()[steps_done_ - 1];
}

raster::FrameBuffer RasterModel::shown_frame() const {
  if (student_ && student_frame_ && view() != View::reference) return student_view_frame();
  return steps_ ? steps_->frame_after(steps_done_) : canvas_.frame();
}

bool RasterModel::press(int x, int y, int button) {
  // In step mode a press on a vertex of the last triangle grabs it instead of adding a click.
  if (button == 0 && step_mode_ && !canvas_.triangles().empty() && canvas_.pending().empty()) {
    const raster::Triangle& t = canvas_.triangles().back();
    for (std::size_t k = 0; k < 3; ++k)
      if (t[k].x == x && t[k].y == y) {
        dragged_vertex_ = k;
        return true;
      }
  }
  if (button == 1) {
    controls_.invoke("undo");
    return true;
  }
  if (button != 0) return false;
  controls_.invoke("click:" + std::to_string(x) + "," + std::to_string(y));
  return true;
}

bool RasterModel::drag(int x, int y) {
  if (!dragged_vertex_ || canvas_.triangles().empty()) return false;
  const raster::Vertex& v = canvas_.triangles().back()[*dragged_vertex_];
  if (v.x != x || v.y != y)
    controls_.invoke("move:" + std::to_string(*dragged_vertex_) + "," + std::to_string(x) + "," + std::to_string(y));
  return true;
}

bool RasterModel::release() {
  if (!dragged_vertex_) return false;
  dragged_vertex_.reset();
  return true;
}

void RasterModel::hover(int x, int y) {
  hover_x_ = x, hover_y_ = y;
  hovering_ = x >= 0 && y >= 0 && x < width_ && y < height_;
}

std::string RasterModel::status() const {
  std::string s = counted(canvas_.triangles().size(), "triangle") + ", next click is vertex " +
                  std::to_string(canvas_.pending().size()) + " of 0-2; frame buffer " + std::to_string(width_) + "x" +
                  std::to_string(height_) + " at zoom " + std::to_string(zoom_);
  if (shown_zoom_ > 0 && shown_zoom_ != zoom_) s += " (" + std::to_string(shown_zoom_) + " to fit the window)";
  if (step_mode_) {
    s += steps_ ? "; step " + std::to_string(steps_done_) + " of " + std::to_string(steps_->steps().size())
                : std::string("; step mode: no triangle yet");
  }
  if (student_) {
    static const char* const names[] = {"reference", "student", "difference"};
    s += std::string("; view ") + names[view_] + "; ";
    s += divergence_ ? "triangle " + std::to_string(divergence_->triangle + 1) + ": " + divergence_->at.message
         : student_compared_ > 0 ? std::string("the student's code agrees with the rule")
                                 : std::string("no triangle drawn by the student's code");
  }
  if (hovering_ && hover_x_ < canvas_.frame().width() && hover_y_ < canvas_.frame().height()) {
    const raster::Rgb8 p = canvas_.frame().pixel(hover_x_, hover_y_);
    char text[64];
    std::snprintf(text, sizeof text, "; pixel (%d, %d) = %d %d %d", hover_x_, hover_y_, p[0], p[1], p[2]);
    s += text;
  }
  return s;
}

void RasterModel::inspect(JsonWriter& json) const {
  const auto point = [&json](int x, int y) { json.begin_array().value(x).value(y).end_array(); };
  json.key("frame_buffer").begin_array().value(width_).value(height_).end_array();
  json.key("zoom").value(zoom_).key("overlay").value(overlay_);
  json.key("triangles").begin_array();
  for (const raster::Triangle& t : canvas_.triangles()) {
    json.begin_object().key("vertices").begin_array();
    for (const raster::Vertex& v : t) point(v.x, v.y);
    json.end_array().key("colors").begin_array();
    for (const raster::Vertex& v : t) json.value(v.color);
    json.end_array().end_object();
  }
  json.end_array().key("pending").begin_array();
  for (const raster::Vertex& v : canvas_.pending()) point(v.x, v.y);
  json.end_array();
  json.key("step_mode").value(step_mode_);
  if (student_) {
    json.key("student").begin_object().key("library").value(context().student_library);
    json.key("functions").begin_array();
    for (const auto& note : student_notes_) json.value(note);
    json.end_array().key("divergence");
    if (divergence_)
      json.begin_object()
          .key("triangle")
          .value(divergence_->triangle)
          .key("x")
          .value(divergence_->at.x)
          .key("y")
          .value(divergence_->at.y)
          .key("message")
          .value(divergence_->at.message)
          .end_object();
    else
      json.null();
    json.end_object();
  }
  if (!steps_) return;
  // The step mode's position: steps done of all, and the current line's values and pixel.
  json.key("step").begin_object().key("done").value(steps_done_).key("of").value(steps_->steps().size());
  if (const raster::ScanSteps::Step* current = current_step()) {
    json.key("line");
    raster::write_json(json, steps_->lines()[current->line]);
    json.key("pixel");
    if (current->x == raster::ScanSteps::kLineStart)
      json.null();
    else
      json.begin_object()
          .key("x")
          .value(current->x)
          .key("color")
          .value(raster::ScanSteps::color_at(steps_->lines()[current->line], current->x))
          .end_object();
  }
  json.end_object();
}

}  // namespace cglab
