// See particles_model.h. The simulation loop, the curve animation, picking and the dumps; the
// controls are declared in particles_controls.cpp.
#include "labs/particles/model/particles_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/counted.h"
#include "core/error.h"
#include "core/output_file.h"
#include "core/profiler.h"
#include "curves/curve_file.h"

namespace cglab {

ParticlesModel::ParticlesModel(LabContext context) : LabModel(std::move(context)) {
  const auto defaults = particles::default_obstacles();
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    obstacles_[i] =
        i < defaults.size() ? defaults[i] : particles::Obstacle{{-2.0 + 0.8 * static_cast<double>(i), -1.2, 1.5}, 0.4};
  particles::ParticleParameters parameters;
  parameters.count = count_;
  system_ = std::make_unique<particles::ParticleSystem>(parameters, seed_, threads_, context_.pool);
  declare_controls();
  if (!context_.student_library.empty()) {
    student_ = std::make_unique<ParticlesStudent>(context_.student_library, context_.student_runner);
    controls_.choice("view", &view_, {"reference", "student", "difference"},
                     "with --student: cglab's step, the student's euler_step and bounce, or the student's with the "
                     "first particle whose step departs from cglab's marked");
  }
  curve_path_ = context_.locate_asset("curves/particles_animation.curve").value_or(std::filesystem::path()).string();
  if (!curve_path_.empty()) load_curve(curve_path_);
  ensure_tails();
}

ParticlesModel::~ParticlesModel() = default;

void ParticlesModel::reset() {
  needs_warmup_ = true;
  if (walker_) walker_->restart(*curve_, curves::steps_for_increment(t_increment_), curve_method());
  history_ = {};
}

void ParticlesModel::load_curve(const std::string& path) {
  try {
    auto sets = curves::read_curve_file(path);
    if (sets.front().size() < 3)
      throw Error(path + ": a curve for this lab needs at least 3 values a line (the emitter x y z)");
    curve_ = std::make_unique<curves::BezierCurve>(std::move(sets));
    curve_path_ = path;
    walker_.reset();
    rebuild_curve();
    curve_message_ = "loaded " + path;
  } catch (const Error& e) {
    // The curve shown stays; the panel says why, and a command or replay that asked for this curve
    // fails (docs/hardening.md: a requested state that could not be reached is an error).
    curve_message_ = e.what();
    throw;
  }
}

void ParticlesModel::save_curve(const std::string& path) const {
  if (!curve_) return;
  write_output_file(
      path, curves::format_curve_text(curve_->points(), "particles lab curve: emitter x y z | attractor x y z | k1"));
}

void ParticlesModel::set_curve_points(curves::ValueSets points) {
  curve_ = std::make_unique<curves::BezierCurve>(std::move(points));
  rebuild_curve();
}

// After the input points change (editor, load): new segments, and the walker keeps its place.
void ParticlesModel::rebuild_curve() {
  curve_ = std::make_unique<curves::BezierCurve>(curve_->points());
  k1_reference_ = particles::k1_curve_reference(curve_->points());
  if (!walker_)
    walker_ = std::make_unique<curves::CurveWalker>(*curve_, curves::steps_for_increment(t_increment_), curve_method());
  else
    walker_->restart(*curve_, curves::steps_for_increment(t_increment_), curve_method());
}

void ParticlesModel::apply_curve_value() {
  const auto v = curve_value();
  particles::apply_curve_sample(v, k1_reference_, k1_, system_->parameters());
  // The switch's point: both methods at the same (segment, t) differ only by rounding.
  const auto direct = curve_->evaluate(walker_->segment(), walker_->t());
  forward_error_ = 0;
  for (std::size_t k = 0; k < direct.size(); ++k) forward_error_ = std::max(forward_error_, std::abs(direct[k] - v[k]));
}

std::span<const double> ParticlesModel::curve_value() const {
  if (student_ && view() != View::reference) {
    const auto mine = student_->curve_value(walker_->segment(), walker_->step());
    if (!mine.empty()) return mine;
  }
  return walker_->value();
}

void ParticlesModel::sync_parameters() {
  auto& q = system_->parameters();
  // The control's k1, scaled by the curve's current sample while it animates (paused too).
  q.k1 = animate_curve_ && walker_ ? particles::animated_k1(curve_value(), k1_reference_, k1_) : k1_;
  q.obstacles.assign(obstacles_.begin(), obstacles_.begin() + obstacle_count_);
  q.life_max = std::max(q.life_max, q.life_min);
  system_->set_threads(threads_);
  if (curve_ && walker_) {
    const int steps = curves::steps_for_increment(t_increment_);
    if (curve_method() != walker_->method() || steps != walker_->steps_per_segment())
      walker_->restart(*curve_, steps, curve_method());
    if (student_ && view() != View::reference) student_->sample_curve(*curve_, walker_->steps_per_segment());
  }
  if (static_cast<std::size_t>(count_) != system_->state().size()) system_->resize(static_cast<std::size_t>(count_));
}

void ParticlesModel::update(double /*dt*/) {
  sync_parameters();
  if (needs_warmup_) {
    needs_warmup_ = false;
    if (animate_curve_ && walker_) apply_curve_value();
    system_->reset(seed_, static_cast<std::size_t>(count_));
    for (int i = 0; i < warmup_steps_; ++i) system_->step();
    tails_.clear();
    inspector_.follow(inspector_.index());  // the particles it followed were re-emitted
    if (pick_bouncing_) pick_bouncing(), pick_bouncing_ = false;
  }
  if (!paused_ || single_step_) {
    single_step_ = false;
    simulate_frame();
  }
  ensure_tails();
}

// No frame simulated yet (or just resized): no motion blur.
void ParticlesModel::ensure_tails() {
  const auto& s = system_->state();
  const std::size_t n = s.size();
  if (tails_.size() == 3 * n) return;
  tails_.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    tails_[3 * i] = static_cast<float>(s.px[i]), tails_[3 * i + 1] = static_cast<float>(s.py[i]),
               tails_[3 * i + 2] = static_cast<float>(s.pz[i]);
}

// One frame of the idle-style loop: move the animated elements, remember where every particle is
// (the start of its motion-blur segment), step, and record the plots.
void ParticlesModel::simulate_frame() {
  const Profiler::Scope scope(context_.profiler, "simulate");  // `cglab bench particles`: the frame's step
  if (animate_curve_ && walker_) {
    walker_->advance();
    apply_curve_value();
  }
  const auto& s = system_->state();
  const std::size_t n = s.size();
  tails_.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    tails_[3 * i] = static_cast<float>(s.px[i]);
    tails_[3 * i + 1] = static_cast<float>(s.py[i]);
    tails_[3 * i + 2] = static_cast<float>(s.pz[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  const Vec3f emitter(system_->parameters().emitter);
  for (int k = 0; k < steps_per_frame_; ++k) {
    inspector_.before(system_->parameters(), s);
    if (student_ && view() != View::reference) {
      const particles::ParticleState before = s;
      system_->step();
      student_->step(system_->parameters(), before, system_->state(), system_->last_emitted());
    } else {
      system_->step();
    }
    inspector_.after(s, system_->last_emitted());
    // A re-emitted particle's segment starts at the emitter, not where it died.
    for (const std::uint32_t i : system_->last_emitted()) {
      tails_[3 * i] = emitter.x, tails_[3 * i + 1] = emitter.y, tails_[3 * i + 2] = emitter.z;
    }
  }
  step_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  record_statistics();
}

void ParticlesModel::record_statistics() {
  const auto st = particles::compute_statistics(system_->state());
  const auto slot = static_cast<std::size_t>(history_.next);
  history_.count[slot] = static_cast<float>(st.count);
  history_.speed[slot] = static_cast<float>(st.mean_speed);
  history_.energy[slot] = static_cast<float>(st.kinetic_energy);
  history_.next = (history_.next + 1) % kHistory;
  history_.size = std::min(history_.size + 1, kHistory);
}

void ParticlesModel::fill_colors(std::vector<std::uint8_t>& out) {
  colors_.fill(system_->state(), static_cast<ColorBy>(appearance_.color_by), appearance_.speed_scale,
               system_->parameters().life_max, system_->pool(), system_->threads(), out);
}

bool ParticlesModel::splatting() const {
  if (!appearance_.blending) return false;
  return appearance_.renderer == kCpu || (appearance_.renderer == kAuto && system_->state().size() > kSplatAbove);
}

// The nearest obstacle hit by the ray (ray–sphere intersection).
bool ParticlesModel::begin_obstacle_drag(const Ray& ray) {
  double best = 1e300;
  dragged_ = -1;
  for (int i = 0; i < obstacle_count_; ++i) {
    const auto& s = obstacles_[static_cast<std::size_t>(i)];
    const Vec3d oc = ray.origin - s.center;
    const double b = dot(oc, ray.direction), c = dot(oc, oc) - s.radius * s.radius, disc = b * b - c;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0 && t < best) best = t, dragged_ = i;
  }
  if (dragged_ < 0) return false;
  drag_offset_ = obstacles_[static_cast<std::size_t>(dragged_)].center - (ray.origin + best * ray.direction);
  return true;
}

void ParticlesModel::drag_obstacle(const Ray& ray) {
  if (dragged_ < 0) return;
  auto& s = obstacles_[static_cast<std::size_t>(dragged_)];
  const Mat4d view = camera_.view_matrix();
  const Vec3d normal{view(2, 0), view(2, 1), view(2, 2)};
  const Vec3d anchor = s.center - drag_offset_;
  const double denom = dot(ray.direction, normal);
  if (std::abs(denom) > 1e-9)
    s.center = ray.origin + ray.direction * (dot(anchor - ray.origin, normal) / denom) + drag_offset_;
  // Within the range its parameter declares, so that the drag is a value `--set` and a replay take.
  for (std::size_t k = 0; k < 3; ++k) s.center[k] = std::clamp(s.center[k], -kObstacleRange, kObstacleRange);
}

void ParticlesModel::pick_bouncing() {
  inspected_ = ParticleInspector::about_to_bounce(system_->parameters(), system_->state());
  inspector_.follow(inspected_);
}

void ParticlesModel::pick_particle(const Ray& ray, double max_angle) {
  inspected_ = ParticleInspector::pick(system_->state(), ray, max_angle);
  inspector_.follow(inspected_);
}

std::string ParticlesModel::status() const {
  char line[160];
  std::snprintf(line, sizeof line, "%s, %.2f ms per frame's steps (%s), %s%s%s",
                counted(system_->state().size(), "particle").c_str(), step_ms_,
                counted(system_->threads(), "thread").c_str(), splatting() ? "cpu splat layer" : "gl primitives",
                paused_ ? ", paused" : "", system_->parameters().turbulence > 0 ? ", turbulence on" : "");
  std::string text = line;
  if (student_ && view() != View::reference && student_->divergence())
    text += "; first divergence: " + student_->divergence()->message;
  if (student_ && view() != View::reference && student_->curve_divergence())
    text += "; curve: " + student_->curve_divergence()->message;
  return text;
}

void ParticlesModel::inspect(JsonWriter& json) const {
  const auto& q = system_->parameters();
  json.key("particles").value(system_->state().size());
  json.key("k1").value(q.k1).key("emitter").value(q.emitter).key("attractor").value(q.attractor);
  if (walker_)
    json.key("curve").begin_object().key("segment").value(walker_->segment()).key("t").value(walker_->t()).end_object();
  if (student_) {
    // The curve's first departing sample: its segment and index j, and the grader's words.
    json.key("student_curve").begin_object().key("note").value(student_->curve_note());
    if (const auto& d = student_->curve_divergence())
      json.key("segment").value(d->segment).key("sample").value(d->sample).key("divergence").value(d->message);
    else
      json.key("divergence").null();
    json.end_object();
  }
  const auto e = explanation();
  if (!e) return;
  const auto i = static_cast<std::size_t>(inspector_.index());
  json.key("inspected").begin_object().key("index").value(inspector_.index());
  json.key("position").value(system_->state().position(i)).key("velocity").value(system_->state().velocity(i));
  json.key("attraction").value(e->attraction).key("drag").value(e->drag).key("force").value(e->force);
  if (const auto& b = inspector_.last_bounce()) {
    json.key("last_bounce").begin_object().key("obstacle").value(b->obstacle).key("normal").value(b->normal);
    json.key("v_n")
        .value(b->v_n)
        .key("v_t")
        .value(b->v_t)
        .key("v_out")
        .value(b->v_out)
        .key("restitution")
        .value(b->restitution)
        .end_object();
  }
  json.end_object();
}

}  // namespace cglab
