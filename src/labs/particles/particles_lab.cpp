// See particles_lab.h. Controls, simulation loop, drawing and mouse; the ImGui panel extras are in
// particles_lab_panel.cpp.
#include "labs/particles/particles_lab.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/data_paths.h"
#include "core/output_file.h"
#include "core/error.h"
#include "curves/curve_file.h"
#include "particles/curve_animation.h"
#include "gl/draw.h"
#include "core/math/orbit.h"
#include "labs/particles/color_scale.h"
#include "labs/particles/segment_text.h"

namespace cglab {

// Profiling (ParticlesLab::FrameProfile): finishes the GL work issued so far and charges the time
// since the last lap to `slot`.
class LapTimer {
 public:
  explicit LapTimer(bool on) : on_(on) {
    if (on_) glFinish(), last_ = std::chrono::steady_clock::now();
  }
  void lap(double* slot, bool finish = true) {
    if (!on_) return;
    if (finish) glFinish();
    const auto now = std::chrono::steady_clock::now();
    *slot = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_;
};

namespace {

constexpr double kFieldOfViewDeg = 45, kNearPlane = 0.1, kFarPlane = 200;
const Vec3d kSceneCentre{0.0, 0.8, 0.0};

void vertex(const Vec3d& p) { glVertex3d(p.x, p.y, p.z); }

// gl*Pointer's "pointer" into the bound buffer object: a byte offset.
const void* buffer_offset(std::size_t bytes) { return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(bytes)); }

void sphere_at(const Vec3d& centre, double radius) {
  glPushMatrix();
  glTranslated(centre.x, centre.y, centre.z);
  gl::draw_sphere(radius);
  glPopMatrix();
}

}  // namespace

ParticlesLab::ParticlesLab() {
  const auto defaults = particles::default_obstacles();
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    obstacles_[i] = i < defaults.size() ? defaults[i] : particles::Obstacle{{-2.0 + 0.8 * static_cast<double>(i), -1.2, 1.5}, 0.4};
  particles::ParticleParameters parameters;
  parameters.count = count_;
  system_ = std::make_unique<particles::ParticleSystem>(parameters, seed_, threads_);
  declare_controls();
  curve_path_ = locate_asset("curves/particles_animation.curve").value_or(std::filesystem::path()).string();
  if (!curve_path_.empty()) load_curve(curve_path_);
}

ParticlesLab::~ParticlesLab() = default;

void ParticlesLab::declare_controls() {
  particles::ParticleParameters& p = system_->parameters();
  // The contract's parameters, named as `cglab particles run --set` names them.
  controls_.number("dt", &p.dt, 0.0005, 0.05, "time step of explicit Euler").with_log_scale();
  controls_.number("restitution", &p.restitution, 0, 1, "bounce c: v <- v_t - c v_n when a particle moves into an obstacle");
  controls_.number("k1", &k1_, -40, 80,
                   "attractor strength (a = k1 d / r^2); with curve.animate the curve's 7th column scales it, "
                   "k1 x c(t) / mean abs(c): over a loop it averages this value, and 0 switches the attractor off");
  controls_.number("k2", &p.k2, 0, 5, "viscous drag toward the wind velocity");
  controls_.vector3("wind", &p.wind, -6, 6, "wind velocity");
  controls_.vector3("attractor", &p.attractor, -6, 6, "attractor position; animated by the curve's columns 4-6");
  controls_.vector3("emitter", &p.emitter, -6, 6, "emitter position; animated by the curve's columns 1-3");
  controls_.vector3("velocity", &p.velocity, -20, 20, "mean ejection velocity of new particles");
  controls_.number("start_radius", &p.start_radius, 0, 5, "at reset the particles start uniformly in a ball of this radius around the emitter (re-emission: at the emitter)");
  controls_.number("velocity_spread", &p.velocity_spread, 0, 5, "ejection velocity spread (radius of a uniform ball)");
  controls_.number("mass", &p.mass, 0.05, 10, "mean mass of new particles (heavier ones feel less drag)").with_log_scale();
  controls_.integer("count", &count_, 0, 1000000, "number of particles");
  controls_.number("near", &p.near, 0, 2, "re-emit particles closer than this to the attractor");
  controls_.number("far", &p.far, 1, 100, "re-emit particles farther than this from the origin");
  controls_.boolean("push_out", &p.push_out, "also move a bouncing particle onto the obstacle's surface");
  controls_.number("turbulence", &p.turbulence, 0, 10, "graduate feature: strength of the swirling ABC-flow wind field (0 = off)");
  controls_.number("turbulence_scale", &p.turbulence_scale, 0.1, 5, "size of the turbulent eddies").with_log_scale();
  controls_.integer("obstacles", &obstacle_count_, 0, kMaxObstacles, "number of spherical obstacles (shift-drag one to move it)");
  for (int i = 0; i < kMaxObstacles; ++i) {
    const std::string name = "obstacle" + std::to_string(i);
    controls_.vector3(name + ".center", &obstacles_[static_cast<std::size_t>(i)].center, -6, 6, "centre of obstacle " + std::to_string(i));
    controls_.number(name + ".radius", &obstacles_[static_cast<std::size_t>(i)].radius, 0.05, 3, "radius of obstacle " + std::to_string(i));
  }
  controls_.integer("steps_per_frame", &steps_per_frame_, 1, 20, "simulation steps per drawn frame");
  controls_.integer("threads", &threads_, 0, 64, "worker threads of the update (0 = all cores)");
  controls_.integer("warmup", &warmup_steps_, 0, 5000, "steps run at reset so the stream starts in its steady state");
  controls_.choice("draw", &draw_mode_, {"lines", "points", "billboards"},
                   "lines: motion blur from the position before the step to the one after; points; view-aligned billboards");
  controls_.choice("color", &color_mode_, {"speed", "age"}, "color by speed (legend at the right) or by remaining life");
  controls_.boolean("blend", &blending_, "additive blending (glowing dense regions)");
  controls_.number("point_size", &point_size_, 1, 8, "point and line width in pixels");
  controls_.number("billboard_size", &billboard_size_, 0.005, 0.3, "billboard side in world units").with_log_scale();
  controls_.number("speed_scale", &speed_scale_, 0.5, 40, "speed at the top of the color legend").with_log_scale();
  controls_.boolean("show_obstacles", &show_obstacles_, "draw the obstacles");
  controls_.choice("renderer", &renderer_, {"auto", "gl", "cpu"},
                   "who draws the particles: gl primitives (the reference), the cpu splat layer (fast on software GL), "
                   "or auto: cpu above 16384 particles; cpu needs blend on");
  controls_.boolean("curve.animate", &animate_curve_, "move emitter and attractor along the Bezier curve, and scale k1 by it");
  controls_.boolean("curve.show", &show_curve_, "draw the curve's input points, each segment's four control points and the curve");
  controls_.number("curve.increment", &t_increment_, 0.0005, 0.2, "t-increment per frame along each segment").with_log_scale();
  controls_.choice("curve.method", &curve_method_, {"direct", "forward"}, "direct: T*M_B*G_B; forward: forward differences (11.2.9)");
  controls_.number("camera.azimuth", &azimuth_deg_, -180, 180, "orbit angle (drag to change)");
  controls_.number("camera.elevation", &elevation_deg_, -89, 89, "orbit height angle (drag to change)");
  controls_.number("camera.distance", &distance_, 2, 60, "camera distance (scroll to change)").with_log_scale();

  controls_.action("pause", "Space", "pause or resume the simulation", [this] { paused_ = !paused_; });
  controls_.action("step", ".", "advance exactly one frame's steps (also while paused)", [this] { single_step_ = true; });
  controls_.action("reset", "r", "re-emit every particle (same seed) and restart the curve", [this] { reset(); });
  controls_.mouse("left-drag", "orbit the camera");
  controls_.mouse("wheel", "move the camera closer or farther");
  controls_.mouse("shift + left-drag on an obstacle", "move the obstacle in the plane facing the camera");
  controls_.action("mode", "m", "cycle lines / points / billboards", [this] { draw_mode_ = (draw_mode_ + 1) % 3; });
  controls_.action("colors", "c", "switch coloring by speed / age", [this] { color_mode_ = 1 - color_mode_; });
  controls_.action("curve.toggle", "b", "show or hide the curve's inputs and control points", [this] { show_curve_ = !show_curve_; });
  controls_.action("curve.switch", "f", "switch direct evaluation / forward differences", [this] { curve_method_ = 1 - curve_method_; });
  controls_.action("curve.faster", "+", "double the t-increment", [this] { t_increment_ = std::min(0.2, t_increment_ * 2); });
  controls_.action("curve.slower", "-", "halve the t-increment", [this] { t_increment_ = std::max(0.0005, t_increment_ / 2); });
  controls_.action("turbulence", "t", "graduate feature on/off: swirling ABC-flow wind field", [this] {
    auto& q = system_->parameters();
    q.turbulence = q.turbulence > 0 ? 0.0 : 6.0;
  });
  controls_.action_with_argument("curve.load", "PATH", "read a curve file (one set of values a line, n >= 3)",
                                 [this](std::string_view path) { load_curve(std::string(path)); })
      .reads_file();
  controls_.action_with_argument("curve.save", "PATH", "write the (edited) curve to a file",
                                 [this](std::string_view path) { save_curve(std::string(path)); })
      .writes_file();
}

void ParticlesLab::setup() {
  // A soft round sprite for the billboards: alpha falls off smoothly to the rim.
  Image sprite(32, 32, 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double dx = (x + 0.5) / 16 - 1, dy = (y + 0.5) / 16 - 1;
      const double a = std::clamp(1.0 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
      std::uint8_t* px = sprite.at(x, y);
      px[0] = px[1] = px[2] = 255;
      px[3] = static_cast<unsigned char>(std::lround(255 * a * a));
    }
  sprite_texture_ = gl::upload_texture(sprite);
  sprite_mips_ = mip_chain(sprite);
  needs_warmup_ = true;
}

void ParticlesLab::teardown() {
  gl::release_texture(sprite_texture_);
  if (layer_texture_) glDeleteTextures(1, &layer_texture_), layer_texture_ = 0, layer_w_ = layer_h_ = 0;
  for (auto& b : buffers_)
    if (b.name) glDeleteBuffers(1, &b.name), b = {};
}

// Copies `bytes` into the buffer object (growing it only when needed) and leaves it bound to
// GL_ARRAY_BUFFER for the next gl*Pointer call.
void ParticlesLab::stream(StreamBuffer& buffer, const void* data, std::size_t bytes) {
  if (!buffer.name) glGenBuffers(1, &buffer.name);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.name);
  if (bytes > buffer.capacity) {
    buffer.capacity = bytes + bytes / 4;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buffer.capacity), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

void ParticlesLab::reset() {
  needs_warmup_ = true;
  if (walker_) walker_->restart(*curve_, curves::steps_for_increment(t_increment_), curve_method_ ? curves::Method::Forward : curves::Method::Direct);
  history_size_ = history_next_ = 0;
}

void ParticlesLab::load_curve(const std::string& path) {
  try {
    auto sets = curves::read_curve_file(path);
    if (sets.front().size() < 3) throw Error(path + ": a curve for this lab needs at least 3 values a line (the emitter x y z)");
    curve_ = std::make_unique<curves::BezierCurve>(std::move(sets));
    curve_path_ = path;
    walker_.reset();
    rebuild_curve();
    curve_message_ = "loaded " + path;
  } catch (const Error& e) {
    curve_message_ = e.what();
    if (!curve_) throw;  // nothing to fall back on: let the command report it
  }
}

void ParticlesLab::save_curve(const std::string& path) const {
  if (!curve_) return;
  write_output_file(path, curves::format_curve_text(curve_->points(), "particles lab curve: emitter x y z | attractor x y z | k1"));
}

// After the input points change (editor, load): new segments, and the walker keeps its place.
void ParticlesLab::rebuild_curve() {
  curve_ = std::make_unique<curves::BezierCurve>(curve_->points());
  k1_reference_ = particles::k1_curve_reference(curve_->points());
  const auto method = curve_method_ ? curves::Method::Forward : curves::Method::Direct;
  if (!walker_) walker_ = std::make_unique<curves::CurveWalker>(*curve_, curves::steps_for_increment(t_increment_), method);
  else walker_->restart(*curve_, curves::steps_for_increment(t_increment_), method);
}

void ParticlesLab::apply_curve_value() {
  const auto v = walker_->value();
  particles::apply_curve_sample(v, k1_reference_, k1_, system_->parameters());
  // The switch's point: both methods at the same (segment, t) differ only by rounding.
  const auto direct = curve_->evaluate(walker_->segment(), walker_->t());
  forward_error_ = 0;
  for (std::size_t k = 0; k < direct.size(); ++k) forward_error_ = std::max(forward_error_, std::abs(direct[k] - v[k]));
}

void ParticlesLab::sync_parameters() {
  auto& q = system_->parameters();
  // The control's k1, scaled by the curve's current sample while it animates (paused too).
  q.k1 = animate_curve_ && walker_ ? particles::animated_k1(walker_->value(), k1_reference_, k1_) : k1_;
  q.obstacles.assign(obstacles_.begin(), obstacles_.begin() + obstacle_count_);
  q.life_max = std::max(q.life_max, q.life_min);
  system_->set_threads(threads_);
  if (curve_ && walker_) {
    const auto method = curve_method_ ? curves::Method::Forward : curves::Method::Direct;
    const int steps = curves::steps_for_increment(t_increment_);
    if (method != walker_->method() || steps != walker_->steps_per_segment()) walker_->restart(*curve_, steps, method);
  }
  if (static_cast<std::size_t>(count_) != system_->state().size()) system_->resize(static_cast<std::size_t>(count_));
}

void ParticlesLab::update(double /*dt*/) {
  sync_parameters();
  if (needs_warmup_) {
    needs_warmup_ = false;
    if (animate_curve_ && walker_) apply_curve_value();
    system_->reset(seed_, static_cast<std::size_t>(count_));
    for (int i = 0; i < warmup_steps_; ++i) system_->step();
    previous_.clear();
  }
  if (paused_ && !single_step_) return;
  single_step_ = false;
  simulate_frame();
}

// One frame of the idle-style loop: move the animated elements, remember where every particle is
// (the start of its motion-blur segment), step, and record the plots.
void ParticlesLab::simulate_frame() {
  const auto frame_start = std::chrono::steady_clock::now();
  if (animate_curve_ && walker_) {
    walker_->advance();
    apply_curve_value();
  }
  const auto& s = system_->state();
  const std::size_t n = s.size();
  previous_.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    previous_[3 * i] = static_cast<float>(s.px[i]);
    previous_[3 * i + 1] = static_cast<float>(s.py[i]);
    previous_[3 * i + 2] = static_cast<float>(s.pz[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  const Vec3f emitter(system_->parameters().emitter);
  for (int k = 0; k < steps_per_frame_; ++k) {
    system_->step();
    // A re-emitted particle's segment starts at the emitter, not where it died.
    for (const std::uint32_t i : system_->last_emitted()) {
      previous_[3 * i] = emitter.x, previous_[3 * i + 1] = emitter.y, previous_[3 * i + 2] = emitter.z;
    }
  }
  step_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  record_statistics();
  if (profiling_) profile_.simulate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
}

void ParticlesLab::record_statistics() {
  const auto st = particles::compute_statistics(system_->state());
  count_history_[static_cast<std::size_t>(history_next_)] = static_cast<float>(st.count);
  speed_history_[static_cast<std::size_t>(history_next_)] = static_cast<float>(st.mean_speed);
  energy_history_[static_cast<std::size_t>(history_next_)] = static_cast<float>(st.kinetic_energy);
  history_next_ = (history_next_ + 1) % kHistory;
  history_size_ = std::min(history_size_ + 1, kHistory);
}

Mat4d ParticlesLab::view_matrix() const {
  const double az = radians(azimuth_deg_), el = radians(elevation_deg_);
  const Vec3d eye = kSceneCentre + Vec3d{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance_;
  return look_at(eye, kSceneCentre, Vec3d{0, 1, 0});
}

Mat4d ParticlesLab::projection_matrix(int width, int height) const {
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double top = kNearPlane * std::tan(radians(kFieldOfViewDeg) / 2);
  return frustum(-top * aspect, top * aspect, -top, top, kNearPlane, kFarPlane);
}

void ParticlesLab::fill_colors() {
  const auto& s = system_->state();
  const std::size_t n = s.size();
  colors_.resize(8 * n);
  // The scale sampled at kColorSteps + 1 points (|error| < 1/kColorSteps of the ramp, under one
  // colour unit): a table look-up per particle instead of the ramp's search and rounding.
  constexpr int kColorSteps = 1024;
  if (color_table_.size() != kColorSteps + 1 || color_table_mode_ != color_mode_) {
    color_table_.resize(kColorSteps + 1);
    for (int k = 0; k <= kColorSteps; ++k) {
      const double f = static_cast<double>(k) / kColorSteps;
      color_table_[static_cast<std::size_t>(k)] = color_mode_ == kBySpeed ? speed_color(f) : age_color(f);
    }
    color_table_mode_ = color_mode_;
  }
  const double life_max = std::max(1, system_->parameters().life_max);
  const double speed_to_index = kColorSteps / speed_scale_;
  const bool by_speed = color_mode_ == kBySpeed;
  constexpr std::size_t kChunk = 16384;
  draw_pool().run((n + kChunk - 1) / kChunk, [&](std::size_t chunk) {
    for (std::size_t i = chunk * kChunk; i < std::min(n, (chunk + 1) * kChunk); ++i) {
      const double f = by_speed ? std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]) * speed_to_index
                                : (1.0 - s.life[i] / life_max) * kColorSteps;
      // NaN and beyond the top → the top, as the ramp clamps.
      const int k = f >= 0 ? (f < kColorSteps ? static_cast<int>(f + 0.5) : kColorSteps) : (f < 0 ? 0 : kColorSteps);
      const Rgba c = color_table_[static_cast<std::size_t>(k)];
      unsigned char* out = &colors_[8 * i];
      // The tail of a motion-blur segment fades out; the head is the particle itself.
      out[0] = c.r, out[1] = c.g, out[2] = c.b, out[3] = static_cast<unsigned char>(c.a / 4);
      out[4] = c.r, out[5] = c.g, out[6] = c.b, out[7] = c.a;
    }
  });
}

void ParticlesLab::draw_particles(const Mat4d& view, LapTimer& timer) {
  gl::DebugGroup group("particles");
  const auto& s = system_->state();
  const std::size_t n = s.size();
  if (n == 0) return;
  if (previous_.size() != 3 * n) {  // no frame simulated yet (or just resized): no blur
    previous_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      previous_[3 * i] = static_cast<float>(s.px[i]), previous_[3 * i + 1] = static_cast<float>(s.py[i]), previous_[3 * i + 2] = static_cast<float>(s.pz[i]);
  }
  if (splatting()) {
    splat_particles(view, timer);
    return;
  }
  // The arrays first (CPU), then the GL calls.
  fill_colors();
  if (draw_mode_ == kBillboards) {
    // View-aligned: the camera's right and up axes are the first two rows of the view rotation.
    const Vec3d right{view(0, 0), view(0, 1), view(0, 2)}, up{view(1, 0), view(1, 1), view(1, 2)};
    const Vec3f r(right * (billboard_size_ / 2)), u(up * (billboard_size_ / 2));
    quads_.resize(20 * n);
    quad_colors_.resize(16 * n);
    const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f p(static_cast<float>(s.px[i]), static_cast<float>(s.py[i]), static_cast<float>(s.pz[i]));
      for (int k = 0; k < 4; ++k) {
        const Vec3f q = p + r * corner[k][0] + u * corner[k][1];
        float* out = &quads_[20 * i + 5 * static_cast<std::size_t>(k)];
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = 0.5f * (corner[k][0] + 1), out[4] = 0.5f * (corner[k][1] + 1);
        std::copy_n(&colors_[8 * i + 4], 4, &quad_colors_[16 * i + 4 * static_cast<std::size_t>(k)]);
      }
    }
  } else {
    lines_.resize(6 * n);
    for (std::size_t i = 0; i < n; ++i) {
      float* out = &lines_[6 * i];
      out[0] = previous_[3 * i], out[1] = previous_[3 * i + 1], out[2] = previous_[3 * i + 2];
      out[3] = static_cast<float>(s.px[i]), out[4] = static_cast<float>(s.py[i]), out[5] = static_cast<float>(s.pz[i]);
    }
  }
  timer.lap(&profile_.fill_ms, false);

  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_LINE_BIT | GL_POINT_BIT | GL_TEXTURE_BIT);
  glDisable(GL_LIGHTING);
  if (blending_) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);  // additive: dense streams glow
    glDepthMask(GL_FALSE);              // particles do not hide each other, only the scene hides them
  } else {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  if (draw_mode_ == kBillboards) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, sprite_texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    stream(buffers_[2], quads_.data(), quads_.size() * sizeof(float));
    glVertexPointer(3, GL_FLOAT, 5 * sizeof(float), buffer_offset(0));
    glTexCoordPointer(2, GL_FLOAT, 5 * sizeof(float), buffer_offset(3 * sizeof(float)));
    stream(buffers_[1], quad_colors_.data(), quad_colors_.size());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, buffer_offset(0));
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(4 * n));
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindTexture(GL_TEXTURE_2D, 0);
  } else {
    // Each gl*Pointer call captures the buffer bound at that moment.
    const bool heads_only = draw_mode_ == kPoints;
    stream(buffers_[0], lines_.data(), lines_.size() * sizeof(float));
    glVertexPointer(3, GL_FLOAT, heads_only ? 6 * sizeof(float) : 0, buffer_offset(heads_only ? 3 * sizeof(float) : 0));
    stream(buffers_[1], colors_.data(), colors_.size());
    glColorPointer(4, GL_UNSIGNED_BYTE, heads_only ? 8 : 0, buffer_offset(heads_only ? 4 : 0));
    if (heads_only) {
      glPointSize(static_cast<float>(point_size_));
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
    } else {
      glLineWidth(static_cast<float>(point_size_) * 0.6f);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(2 * n));
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopAttrib();
  profile_.splat_ms = 0;
  timer.lap(&profile_.particles_ms);
}

ThreadPool& ParticlesLab::draw_pool() {
  const int wanted = threads_ > 0 ? threads_ : hardware_threads();
  if (!draw_pool_ || draw_pool_->size() != wanted) draw_pool_ = std::make_unique<ThreadPool>(wanted);
  return *draw_pool_;
}

bool ParticlesLab::splatting() const {
  if (!blending_) return false;
  return renderer_ == kCpu || (renderer_ == kAuto && system_->state().size() > kSplatAbove);
}

// The CPU splat path (splat_layer.h): GL's depth after the scene, the particles rasterised into the
// layer, the layer added onto the frame.
void ParticlesLab::splat_particles(const Mat4d& view, LapTimer& timer) {
  const auto& s = system_->state();
  fill_colors();
  timer.lap(&profile_.fill_ms, false);
  const int w = viewport_w_, h = viewport_h_;
  splat_.begin(w, h, projection_matrix(w, h) * view);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, splat_.depth());
  glPopClientAttrib();
  const auto start = std::chrono::steady_clock::now();
  if (draw_mode_ == kBillboards) {
    const Vec3d right{view(0, 0), view(0, 1), view(0, 2)}, up{view(1, 0), view(1, 1), view(1, 2)};
    splat_.sprites(s, colors_, right, up, billboard_size_, sprite_mips_, &draw_pool());
  } else if (draw_mode_ == kPoints) {
    splat_.points(s, colors_, static_cast<float>(point_size_), &draw_pool());
  } else {
    splat_.lines(previous_, s, colors_, static_cast<float>(point_size_) * 0.6f, &draw_pool());
  }
  profile_.splat_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  profile_.fragments = splat_.fragments();
  composite_layer();
  timer.lap(&profile_.particles_ms);
}

// Adds the splat layer onto the frame: one texture upload, then textured quads over the runs of
// touched tiles with glBlendFunc(GL_ONE, GL_ONE) (the layer holds colour·alpha already).
void ParticlesLab::composite_layer() {
  const int w = splat_.width(), h = splat_.height();
  if (w == 0 || h == 0) return;
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_TEXTURE_BIT);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);
  if (!layer_texture_) glGenTextures(1, &layer_texture_);
  glBindTexture(GL_TEXTURE_2D, layer_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  if (w != layer_w_ || h != layer_h_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, splat_.pixels());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    layer_w_ = w, layer_h_ = h;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, splat_.pixels());
  }
  // One quad per horizontal run of touched tiles: (x, y, u, v) per corner, in pixels and texels.
  tile_quads_.clear();
  const float tile = SplatLayer::kTile, fw = static_cast<float>(w), fh = static_cast<float>(h);
  for (int ty = 0; ty < splat_.tiles_y(); ++ty)
    for (int tx = 0; tx < splat_.tiles_x();) {
      if (!splat_.tile_touched(tx, ty)) {
        ++tx;
        continue;
      }
      const int run = tx;
      while (tx < splat_.tiles_x() && splat_.tile_touched(tx, ty)) ++tx;
      const float x0 = static_cast<float>(run) * tile, x1 = std::min(fw, static_cast<float>(tx) * tile);
      const float y0 = static_cast<float>(ty) * tile, y1 = std::min(fh, static_cast<float>(ty + 1) * tile);
      for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1}, std::pair{x0, y1}}) {
        tile_quads_.insert(tile_quads_.end(), {x, y, x / fw, y / fh});
      }
    }
  if (!tile_quads_.empty()) {
    const gl::PixelProjection pixels(w, h);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 4 * sizeof(float), tile_quads_.data());
    glTexCoordPointer(2, GL_FLOAT, 4 * sizeof(float), tile_quads_.data() + 2);
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(tile_quads_.size() / 4));
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glPopClientAttrib();
  glPopAttrib();
}

void ParticlesLab::draw_obstacles() {
  if (!show_obstacles_) return;
  gl::DebugGroup group("obstacles");
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const float specular[] = {0.5f, 0.5f, 0.5f, 1.f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.f);
  for (int i = 0; i < obstacle_count_; ++i) {
    const auto& o = obstacles_[static_cast<std::size_t>(i)];
    if (i == dragged_) glColor3f(0.95f, 0.75f, 0.35f);
    else glColor3f(0.42f, 0.48f, 0.58f);
    sphere_at(o.center, o.radius);
  }
  glPopAttrib();
}

void ParticlesLab::draw_markers() {
  const auto& q = system_->parameters();
  glPushAttrib(GL_ENABLE_BIT | GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  {
    gl::DebugGroup group("emitter");
    glColor3f(0.2f, 0.9f, 0.35f);
    sphere_at(q.emitter, 0.09);
    // The mean ejection velocity as a short line.
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    vertex(q.emitter);
    vertex(q.emitter + q.velocity * 0.12);
    glEnd();
    glEnable(GL_LIGHTING);
  }
  {
    gl::DebugGroup group("attractor");
    // Size grows with |k1|, color says attract (warm) or repel (cold).
    if (q.k1 >= 0) glColor3f(1.0f, 0.45f, 0.15f);
    else glColor3f(0.3f, 0.6f, 1.0f);
    sphere_at(q.attractor, 0.08 + 0.006 * std::min(40.0, std::abs(q.k1)));
  }
  glPopAttrib();
}

void ParticlesLab::draw_curve_constraints() {
  if (!show_curve_ || !curve_) return;
  gl::DebugGroup group("curve");
  glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
  glDisable(GL_LIGHTING);
  const std::size_t dim = curve_->dimension();
  // One 3D track per position the curve animates: the emitter (columns 0-2), the attractor (3-5).
  for (std::size_t first = 0; first + 3 <= std::min<std::size_t>(dim, 6); first += 3) {
    const bool emitter = first == 0;
    glColor3f(1, 1, 1);
    for (const auto& p : curve_->points()) sphere_at(particles::column_vector(p, first), 0.06);  // inputs
    for (std::size_t s = 0; s < curve_->segment_count(); ++s) {
      const auto g = curve_->geometry(s);
      glColor3f(0.5f, 0.5f, 0.55f);  // the control polygon
      glLineWidth(1.f);
      glBegin(GL_LINE_STRIP);
      for (const auto& row : g) vertex(particles::column_vector(row, first));
      glEnd();
      glColor3f(1.0f, 0.85f, 0.2f);  // P1, P4: the midpoints the curve passes through
      sphere_at(particles::column_vector(g[0], first), 0.035);
      glColor3f(0.2f, 0.85f, 1.0f);  // P2, P3: the tangent handles
      sphere_at(particles::column_vector(g[1], first), 0.03);
      sphere_at(particles::column_vector(g[2], first), 0.03);
      if (emitter) glColor3f(0.3f, 1.0f, 0.45f);
      else glColor3f(1.0f, 0.5f, 0.2f);
      glLineWidth(2.f);
      glBegin(GL_LINE_STRIP);
      for (int j = 0; j <= 40; ++j) vertex(particles::column_vector(curve_->evaluate(s, j / 40.0), first));
      glEnd();
    }
  }
  glPopAttrib();
}

void ParticlesLab::draw_legend(int width, int height) {
  gl::DebugGroup group("legend");
  const gl::PixelProjection pixels(width, height);
  glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  // On the left edge: in the window the parameter panel sits on the right (and the status box at
  // the top left ends above 85 % of the height).
  const double x0 = 24, x1 = 44, y0 = height * 0.15, y1 = height * 0.85;
  glBegin(GL_QUAD_STRIP);
  for (int k = 0; k <= 32; ++k) {
    const double f = k / 32.0;
    const Rgba c = color_mode_ == kBySpeed ? speed_color(f) : age_color(f);
    glColor3ub(c.r, c.g, c.b);
    glVertex2d(x0, y0 + f * (y1 - y0));
    glVertex2d(x1, y0 + f * (y1 - y0));
  }
  glEnd();
  glColor3f(0.85f, 0.85f, 0.9f);
  glLineWidth(1.f);
  glBegin(GL_LINE_LOOP);
  glVertex2d(x0, y0), glVertex2d(x1, y0), glVertex2d(x1, y1), glVertex2d(x0, y1);
  glEnd();
  // Tick marks at quarters; the numbers are drawn by the 7-segment digits beside the bar.
  char label[32];
  for (int k = 0; k <= 4; ++k) {
    const double y = y0 + k / 4.0 * (y1 - y0);
    glBegin(GL_LINES);
    glVertex2d(x1, y), glVertex2d(x1 + 6, y);
    glEnd();
    const double value = color_mode_ == kBySpeed ? speed_scale_ * k / 4.0 : 100.0 * k / 4.0;
    std::snprintf(label, sizeof label, color_mode_ == kBySpeed ? "%.1f" : "%.0f", value);
    draw_segment_text(label, x1 + 10, y - 6, 12, /*align_right=*/false);
  }
  glPopAttrib();
}

void ParticlesLab::draw(int width, int height) {
  viewport_w_ = width, viewport_h_ = height;
  LapTimer timer(profiling_);
  glClearColor(0.05f, 0.06f, 0.09f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  gl::load_matrix(projection_matrix(width, height));
  glMatrixMode(GL_MODELVIEW);
  const Mat4d view = view_matrix();
  gl::load_matrix(view);
  // The light sits up and to the side of the camera, fixed in the world.
  const float light_position[] = {4.f, 8.f, 6.f, 1.f}, ambient[] = {0.25f, 0.25f, 0.28f, 1.f}, diffuse[] = {0.9f, 0.9f, 0.85f, 1.f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, diffuse);
  {
    gl::DebugGroup group("ground-grid");
    glDisable(GL_LIGHTING);
    glColor3f(0.16f, 0.18f, 0.23f);
    glBegin(GL_LINES);
    for (int k = -6; k <= 6; ++k) {
      glVertex3d(k, -1.5, -6), glVertex3d(k, -1.5, 6);
      glVertex3d(-6, -1.5, k), glVertex3d(6, -1.5, k);
    }
    glEnd();
  }
  draw_obstacles();
  draw_markers();
  draw_curve_constraints();
  timer.lap(&profile_.scene_ms);
  draw_particles(view, timer);
  draw_legend(width, height);
  timer.lap(&profile_.legend_ms);
}

bool ParticlesLab::ray_through(double x, double y, Vec3d* origin, Vec3d* direction) const {
  bool ok = false;
  const Mat4d inverse_pv = inverse(projection_matrix(viewport_w_, viewport_h_) * view_matrix(), &ok);
  if (!ok) return false;
  const double nx = 2 * x / viewport_w_ - 1, ny = 2 * y / viewport_h_ - 1;
  const Vec4d a = inverse_pv * Vec4d{nx, ny, -1, 1}, b = inverse_pv * Vec4d{nx, ny, 1, 1};
  *origin = a.xyz() / a.w;
  *direction = normalize(b.xyz() / b.w - *origin);
  return true;
}

// The nearest obstacle under the cursor, by ray–sphere intersection.
bool ParticlesLab::pick_obstacle(double x, double y) {
  Vec3d o, d;
  if (!ray_through(x, y, &o, &d)) return false;
  double best = 1e300;
  dragged_ = -1;
  for (int i = 0; i < obstacle_count_; ++i) {
    const auto& s = obstacles_[static_cast<std::size_t>(i)];
    const Vec3d oc = o - s.center;
    const double b = dot(oc, d), c = dot(oc, oc) - s.radius * s.radius, disc = b * b - c;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0 && t < best) best = t, dragged_ = i;
  }
  if (dragged_ < 0) return false;
  drag_offset_ = obstacles_[static_cast<std::size_t>(dragged_)].center - (o + best * d);
  return true;
}

bool ParticlesLab::mouse(const MouseEvent& event) {
  switch (event.type) {
    case MouseEvent::Type::Press:
      if (event.button != 0) return false;
      last_x_ = event.x, last_y_ = event.y;
      if (event.shift && pick_obstacle(event.x, event.y)) dragging_obstacle_ = true;
      else orbiting_ = true;
      return true;
    case MouseEvent::Type::Release:
      if (event.button != 0) return false;
      orbiting_ = dragging_obstacle_ = false;
      dragged_ = -1;
      return true;
    case MouseEvent::Type::Move:
      if (dragging_obstacle_) {
        // Move the sphere in the plane through its centre facing the camera.
        auto& s = obstacles_[static_cast<std::size_t>(dragged_)];
        Vec3d o, d;
        if (!ray_through(event.x, event.y, &o, &d)) return true;
        const Mat4d view = view_matrix();
        const Vec3d normal{view(2, 0), view(2, 1), view(2, 2)};
        const Vec3d anchor = s.center - drag_offset_;
        const double denom = dot(d, normal);
        if (std::abs(denom) > 1e-9) s.center = o + d * (dot(anchor - o, normal) / denom) + drag_offset_;
        return true;
      }
      if (!orbiting_) return false;
      orbit_by_drag(azimuth_deg_, elevation_deg_, event.x - last_x_, event.y - last_y_);
      last_x_ = event.x, last_y_ = event.y;
      return true;
    case MouseEvent::Type::Scroll:
      distance_ = zoom_by_scroll(distance_, event.scroll, 2.0, 60.0);
      return true;
  }
  return false;
}

std::string ParticlesLab::status() const {
  char line[160];
  std::snprintf(line, sizeof line, "%zu particles, %.2f ms per frame's steps (%d threads), %s%s%s", system_->state().size(), step_ms_,
                system_->threads(), splatting() ? "cpu splat layer" : "gl primitives", paused_ ? ", paused" : "", system_->parameters().turbulence > 0 ? ", turbulence on" : "");
  return line;
}

std::unique_ptr<Lab> make_particles_lab(const LabContext& /*context*/) { return std::make_unique<ParticlesLab>(); }

}  // namespace cglab
