// See raytrace_lab.h. Scene discovery and loading, the orbit camera, progressive tile rendering
// within a per-frame time budget, the glDrawPixels of the chosen view and the BVH overlay.
#include "labs/raytrace/raytrace_lab.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/data_paths.h"
#include "core/error.h"
#include "gl/gl.h"
#include "core/math/orbit.h"
#include "raytrace/scene_parser.h"
#include "spd/scene_catalog.h"

namespace cglab {

namespace fs = std::filesystem;
using namespace raytrace;

namespace {

std::array<std::uint8_t, 3> id_color(std::uint32_t id) {
  if (id == 0) return {0, 0, 0};
  std::uint32_t h = id * 2654435761u;
  h ^= h >> 15;
  return {static_cast<std::uint8_t>(64 + (h & 0xBF)), static_cast<std::uint8_t>(64 + ((h >> 8) & 0xBF)),
          static_cast<std::uint8_t>(64 + ((h >> 16) & 0xBF))};
}

constexpr double kOrbitStep = 10;  // degrees per orbit action

}  // namespace

RaytraceLab::RaytraceLab() {
  scenes_ = spd::scene_catalog(data_paths().scene_dirs);
  for (const auto& entry : scenes_) scene_names_.push_back(entry.name);
  if (scene_names_.empty()) scene_names_.push_back("(no scenes found)");
  for (std::size_t i = 0; i < scene_names_.size(); ++i)
    if (scene_names_[i] == "spheres.scene") scene_index_ = static_cast<int>(i);

  controls_.choice("scene", &scene_index_, scene_names_, "scene: the files in the scene folders (`cglab paths` lists them), then the SPD scenes, generated on first use").changed([this] { load_selected(); });
  controls_.choice("view", &view_, {"color", "ids", "normals", "depth"}, "what the image shows").changed([this] { pixels_dirty_ = true; });
  auto orbit = [this] {
    apply_orbit();
    restart();
  };
  controls_.number("camera.azimuth", &azimuth_, -180, 180, "orbit about the up vector through the look-at point (degrees)").changed(orbit);
  controls_.number("camera.elevation", &elevation_, -85, 85, "orbit up/down (degrees)").changed(orbit);
  controls_.number("camera.distance", &distance_scale_, 0.05, 20, "eye distance relative to the file's").with_log_scale().changed(orbit);
  controls_.integer("passes", &max_passes_, 1, 1024, "refinement passes: the first casts one ray per pixel center, each further one 4 stratified samples (cglab shot: the first pass, complete)");
  controls_.integer("threads", &threads_, 0, 256, "render threads (0: all cores)");
  controls_.number("budget_ms", &budget_ms_, 0, 1000, "render time per frame in ms (0: a whole pass per frame; cglab shot ignores it)");
  controls_.integer("scale", &scale_percent_, 5, 200, "render size in percent of the scene's image size").changed([this] { restart(); });
  controls_.boolean("bvh", &bvh_overlay_, "draw the top levels of the BVH over the image");
  controls_.integer("bvh.levels", &bvh_levels_, 1, 16, "BVH levels drawn by the overlay");

  controls_.action("reload", "r", "read the scene file again", [this] { load_selected(); });
  auto step_scene = [this](int d) {
    const int n = static_cast<int>(scene_names_.size());
    controls_.set("scene", std::to_string(((scene_index_ + d) % n + n) % n));
  };
  controls_.action("next-scene", "n", "the next scene file", [step_scene] { step_scene(1); });
  controls_.action("prev-scene", "p", "the previous scene file", [step_scene] { step_scene(-1); });
  auto nudge = [this](const char* key, double value) { controls_.set(key, format_number(value)); };
  controls_.action("orbit-left", "Left", "orbit 10 degrees left", [this, nudge] { nudge("camera.azimuth", std::max(-180.0, azimuth_ - kOrbitStep)); });
  controls_.action("orbit-right", "Right", "orbit 10 degrees right", [this, nudge] { nudge("camera.azimuth", std::min(180.0, azimuth_ + kOrbitStep)); });
  controls_.action("orbit-up", "Up", "orbit 10 degrees up", [this, nudge] { nudge("camera.elevation", std::min(85.0, elevation_ + kOrbitStep)); });
  controls_.action("orbit-down", "Down", "orbit 10 degrees down", [this, nudge] { nudge("camera.elevation", std::max(-85.0, elevation_ - kOrbitStep)); });
  controls_.action("zoom-in", "+", "move the eye 20% closer", [this, nudge] { nudge("camera.distance", std::max(0.05, distance_scale_ / 1.25)); });
  controls_.action("zoom-out", "-", "move the eye 25% farther", [this, nudge] { nudge("camera.distance", std::min(20.0, distance_scale_ * 1.25)); });
  controls_.action("reset-camera", "Home", "the scene file's own camera", [this] {
    azimuth_ = elevation_ = 0;
    distance_scale_ = 1;
    apply_orbit();
    restart();
  });
  controls_.action("next-view", "v", "cycle color / ids / normals / depth", [this] { controls_.set("view", std::to_string((view_ + 1) % 4)); });
  controls_.action("toggle-bvh", "b", "BVH overlay on/off", [this] { bvh_overlay_ = !bvh_overlay_; });
  controls_.mouse("left-drag", "orbit the eye about the look-at point (re-renders progressively)");
  controls_.mouse("wheel", "move the eye closer or farther");
}

void RaytraceLab::setup() { load_selected(); }

void RaytraceLab::load_selected() {
  if (scenes_.empty()) {
    error_ = "no scenes found";
    return;
  }
  const spd::SceneEntry& entry = scenes_[static_cast<std::size_t>(std::clamp(scene_index_, 0, static_cast<int>(scenes_.size()) - 1))];
  fs::path file;
  try {
    file = spd::scene_file(entry, data_paths().spd_cache_dir);
    auto scene = std::make_unique<Scene>(load_scene(file.string()));
    auto accel = std::make_unique<Accelerator>(*scene);
    accel_ = std::move(accel);  // the old accelerator refers to the old scene: replace it first
    scene_ = std::move(scene);
    file_camera_ = scene_->camera;
    error_.clear();
  } catch (const Error& e) {
    error_ = e.what();  // keep showing the previous scene
  }
  loaded_file_ = file;
  std::error_code ec;
  loaded_time_ = fs::last_write_time(file, ec);
  apply_orbit();
  restart();
}

void RaytraceLab::apply_orbit() {
  if (!scene_) return;
  const Camera& f = file_camera_;
  Camera c = f;
  const Vec3d up = normalize(f.up);
  const Vec3d offset = f.eye - f.center;
  // Azimuth turns the offset about the up axis; elevation tilts it toward up, kept short of the
  // pole so that gluLookAt's up never becomes parallel to the view.
  Vec3d turned = rotation3_axis_angle(up, radians(azimuth_)) * offset;
  const double len = length(turned);
  const double e0 = std::asin(std::clamp(dot(turned / len, up), -1.0, 1.0));
  const double e = std::clamp(e0 + radians(elevation_), radians(-85.0), radians(85.0));
  Vec3d flat = turned - up * dot(turned, up);
  if (!(length_squared(flat) > 0)) flat = normalize(cross(up, Vec3d(1, 0, 0))) + normalize(cross(up, Vec3d(0, 1, 0)));
  flat = normalize(flat);
  c.eye = f.center + (flat * std::cos(e) + up * std::sin(e)) * (len * distance_scale_);
  c.width = std::max(2, f.width * scale_percent_ / 100);
  c.height = std::max(2, f.height * scale_percent_ / 100);
  scene_->camera = c;
}

void RaytraceLab::restart() {
  if (!scene_) return;
  apply_orbit();
  frame_ = Frame(scene_->camera.width, scene_->camera.height);
  tiles_ = make_tiles(frame_.width, frame_.height, 16);
  // Center-out order: what the eye looks at first appears first.
  const double cx = frame_.width / 2.0, cy = frame_.height / 2.0;
  std::stable_sort(tiles_.begin(), tiles_.end(), [&](const Tile& a, const Tile& b) {
    auto d = [&](const Tile& t) { return std::hypot((t.x0 + t.x1) / 2.0 - cx, (t.y0 + t.y1) / 2.0 - cy); };
    return d(a) < d(b);
  });
  pass_ = 0;
  next_tile_ = 0;
  done_ = false;
  pixels_dirty_ = true;
}

void RaytraceLab::render_some(double budget_seconds) {
  if (!scene_ || done_) return;
  const int threads = resolve_threads(threads_);
  const RayCamera camera(scene_->camera);
  const Tracer tracer(*scene_, *accel_);
  const auto start = std::chrono::steady_clock::now();
  const int pass_at_start = pass_;
  for (;;) {
    const std::size_t batch = std::min(tiles_.size() - next_tile_, static_cast<std::size_t>(threads) * 2);
    const int spp = pass_ == 0 ? 1 : 4;
    std::vector<RayStats> stats(static_cast<std::size_t>(threads));
    for_each_tile(static_cast<int>(batch), threads, [&](int t, int worker) {
      render_tile(tracer, camera, tiles_[next_tile_ + static_cast<std::size_t>(t)], spp, pass_, frame_, stats[static_cast<std::size_t>(worker)]);
    });
    for (const auto& s : stats) {
      total_stats_ += s;
      window_rays_ += s.total();
    }
    next_tile_ += batch;
    pixels_dirty_ = true;
    if (next_tile_ == tiles_.size()) {
      next_tile_ = 0;
      if (++pass_ >= passes()) {
        done_ = true;
        return;
      }
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (budget_seconds > 0 ? elapsed >= budget_seconds : pass_ != pass_at_start) return;
  }
}

void RaytraceLab::update(double dt) {
  reload_check_ += dt;
  if (reload_check_ >= 0.5 && !loaded_file_.empty()) {
    reload_check_ = 0;
    std::error_code ec;
    const auto t = fs::last_write_time(loaded_file_, ec);
    if (!ec && t != loaded_time_) load_selected();
  }
  const auto start = std::chrono::steady_clock::now();
  render_some(offline_ ? 0.0 : budget_ms_ / 1000.0);  // 0: until the pass is complete
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The readout is the tracer's speed: rays per second spent tracing (not per frame, which also
  // draws), averaged over about a second of frames, and shown from the first frame on.
  window_seconds_ += std::max(dt, spent);
  if (window_rays_ > 0) window_trace_seconds_ += spent;
  if (window_trace_seconds_ > 0 && (window_seconds_ >= 1.0 || mrays_per_second_ == 0))
    mrays_per_second_ = static_cast<double>(window_rays_) / window_trace_seconds_ / 1e6;
  if (window_seconds_ >= 1.0) {
    window_seconds_ = window_trace_seconds_ = 0;
    window_rays_ = 0;
  }
}

bool RaytraceLab::animating() const { return scene_ && !done_; }

void RaytraceLab::refresh_pixels() {
  pixels_dirty_ = false;
  const int w = frame_.width, h = frame_.height;
  pixels_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0);
  float max_depth = 0;
  if (view_ == kDepth)
    for (std::size_t k = 0; k < frame_.depth.size(); ++k)
      if (frame_.samples[k] && std::isfinite(frame_.depth[k])) max_depth = std::max(max_depth, frame_.depth[k]);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t k = frame_.index(i, j);
      std::uint8_t* p = &pixels_[k * 3];  // glDrawPixels rows are bottom-up, like the frame
      if (!frame_.samples[k]) {
        const std::uint8_t g = ((i / 8 + j / 8) % 2) ? 40 : 52;  // not rendered yet
        p[0] = p[1] = p[2] = g;
        continue;
      }
      switch (view_) {
        case kColor: {
          const Vec3d c = frame_.color(i, j);
          p[0] = to_byte(c.x), p[1] = to_byte(c.y), p[2] = to_byte(c.z);
          break;
        }
        case kIds: {
          const auto c = id_color(frame_.ids[k]);
          p[0] = c[0], p[1] = c[1], p[2] = c[2];
          break;
        }
        case kNormals: {
          const Vec3f n = frame_.normals[k];
          if (length_squared(n) > 0) p[0] = to_byte(0.5 * (n.x + 1)), p[1] = to_byte(0.5 * (n.y + 1)), p[2] = to_byte(0.5 * (n.z + 1));
          break;
        }
        default: {
          const float d = frame_.depth[k];
          if (std::isfinite(d) && max_depth > 0) p[0] = p[1] = p[2] = to_byte(1.0 - 0.85 * d / max_depth);
          break;
        }
      }
    }
}

void RaytraceLab::draw(int width, int height) {
  glClearColor(0.12f, 0.12f, 0.14f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!scene_ || frame_.width == 0) return;
  if (pixels_dirty_) refresh_pixels();
  // Fit the image to the window, centered.
  const double zoom = std::min(static_cast<double>(width) / frame_.width, static_cast<double>(height) / frame_.height);
  const int x0 = static_cast<int>((width - frame_.width * zoom) / 2), y0 = static_cast<int>((height - frame_.height * zoom) / 2);
  {
    gl::DebugGroup group("image");
    glWindowPos2i(x0, y0);
    glPixelZoom(static_cast<float>(zoom), static_cast<float>(zoom));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(frame_.width, frame_.height, GL_RGB, GL_UNSIGNED_BYTE, pixels_.data());
    glPixelZoom(1.f, 1.f);
  }
  if (bvh_overlay_) draw_bvh_overlay(x0, y0, zoom);
}

void RaytraceLab::draw_bvh_overlay(int x0, int y0, double zoom) const {
  const Bvh& bvh = accel_->bvh();
  if (bvh.nodes.empty()) return;
  const Camera& c = scene_->camera;
  gl::DebugGroup group("bvh");
  glViewport(x0, y0, static_cast<int>(frame_.width * zoom), static_cast<int>(frame_.height * zoom));
  // Our frustum spans the outer pixel centers; GL's spans the viewport edges: widen by half a pixel.
  const double dx = (c.right - c.left) / (c.width - 1) / 2, dy = (c.top - c.bottom) / (c.height - 1) / 2;
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(c.left - dx, c.right + dx, c.bottom - dy, c.top + dy, c.near, c.near * 1e6);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  gl::load_matrix(look_at(c.eye, c.center, c.up));
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glBegin(GL_LINES);
  struct Item {
    std::uint32_t node;
    int level;
  };
  std::vector<Item> stack{{0, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const BvhNode& n = bvh.nodes[it.node];
    const float shade = 1.0f - 0.7f * static_cast<float>(it.level) / static_cast<float>(std::max(1, bvh_levels_));
    glColor3f(1.0f * shade, 0.85f * shade, 0.2f);
    for (int e = 0; e < 12; ++e) {
      // Edge e runs along axis e / 4 with the other two coordinates from the bits of e % 4.
      const int axis = e / 4, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      float p[3], q[3];
      p[axis] = n.lo[axis], q[axis] = n.hi[axis];
      p[a1] = q[a1] = (e & 1) ? n.hi[a1] : n.lo[a1];
      p[a2] = q[a2] = (e & 2) ? n.hi[a2] : n.lo[a2];
      glVertex3fv(p);
      glVertex3fv(q);
    }
    if (n.count == 0 && it.level + 1 < bvh_levels_) {
      stack.push_back({n.first, it.level + 1});
      stack.push_back({n.first + 1, it.level + 1});
    }
  }
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

bool RaytraceLab::mouse(const MouseEvent& event) {
  switch (event.type) {
    case MouseEvent::Type::Press:
      if (event.button != 0) return false;
      dragging_ = true;
      drag_x_ = event.x, drag_y_ = event.y;
      return true;
    case MouseEvent::Type::Release:
      dragging_ = false;
      return event.button == 0;
    case MouseEvent::Type::Move: {
      if (!dragging_) return false;
      const double da = -(event.x - drag_x_) * 0.3, de = -(event.y - drag_y_) * 0.3;
      drag_x_ = event.x, drag_y_ = event.y;
      controls_.set("camera.azimuth", format_number(std::remainder(azimuth_ + da, 360.0)));
      controls_.set("camera.elevation", format_number(std::clamp(elevation_ + de, -85.0, 85.0)));
      return true;
    }
    case MouseEvent::Type::Scroll:
      controls_.set("camera.distance", format_number(zoom_by_scroll(distance_scale_, event.scroll, 0.05, 20.0)));
      return true;
  }
  return false;
}

std::string RaytraceLab::status() const {
  if (!scene_) return error_.empty() ? "no scene" : error_;
  char text[256];
  std::snprintf(text, sizeof text, "%s: %u objects, %dx%d, pass %d/%d%s, %.2f Mrays/s", scene_names_[static_cast<std::size_t>(scene_index_)].c_str(),
                scene_->object_count, frame_.width, frame_.height, std::min(pass_ + 1, passes()), passes(), done_ ? " (done)" : "",
                mrays_per_second_);
  return error_.empty() ? text : std::string(text) + " | " + error_;
}

std::unique_ptr<Lab> make_raytrace_lab(const LabContext& /*context*/) { return std::make_unique<RaytraceLab>(); }

}  // namespace cglab
