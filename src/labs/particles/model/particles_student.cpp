// See particles_student.h. The two calls of a step are one batch each: 20000 particles are two
// messages per frame, not 40000 round trips.
#include "labs/particles/model/particles_student.h"

#include <algorithm>
#include <cmath>

#include "exercise/particles_exercise.h"
#include "exercise/wire.h"
#include "particles/particle_step_reference.h"

namespace cglab {

namespace {

constexpr int kEulerStep = 0, kBounce = 1, kBezierSamples = 2;  // exercise_functions(particles) order
constexpr const char* kNames[] = {"euler_step", "bounce", "bezier_samples"};
constexpr std::size_t kMaxCurveValues = std::size_t(1) << 22;  // samples × dimension, all segments
constexpr std::size_t kValuesPerParticle = 7;                  // p, v, mass
constexpr long long kFrameMilliseconds = 2000;                 // one frame's two calls together

particles::ReferenceParticle particle_of(const std::vector<double>& values, std::size_t i, int life) {
  const double* v = values.data() + i * kValuesPerParticle;
  return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], life};
}

std::vector<double> slice(const std::vector<double>& values, std::size_t i) {
  return {values.begin() + std::ptrdiff_t(i * kValuesPerParticle),
          values.begin() + std::ptrdiff_t((i + 1) * kValuesPerParticle)};
}

}  // namespace

ParticlesStudent::ParticlesStudent(const std::string& library, const std::string& runner)
    : library_(std::make_unique<exercise::StudentLibrary>(
          exercise::StudentOptions{exercise::Lab::particles, library, runner, 1024})) {}

std::optional<std::vector<double>> ParticlesStudent::call(int function, const std::vector<double>& arguments,
                                                          std::size_t count, std::size_t size) {
  const std::string name = kNames[function];
  exercise::CallOutcome outcome =
      library_->call_batch(function, int(count), arguments, exercise::monotonic_ms() + kFrameMilliseconds);
  const bool finite =
      std::all_of(outcome.values.begin(), outcome.values.end(), [](double v) { return std::isfinite(v); });
  if (outcome.done() && finite && outcome.values.size() == count * size) return outcome.values;
  using Kind = exercise::CallOutcome::Kind;
  if (outcome.kind == Kind::missing) {
    notes_.push_back(name + ": cglab's (not in your library)");
  } else if (outcome.done()) {
    broken_ = "cglab's (yours returned NaN; the lab stays on its own)";
    notes_.push_back(name + ": " + broken_);
  } else if (outcome.kind == Kind::crashed || outcome.kind == Kind::timed_out || outcome.kind == Kind::invalid) {
    // Not tried again on every frame: the lab stays on the reference.
    broken_ = "cglab's (yours " + outcome.describe() + " in a step of " + std::to_string(count) +
              (function == kBezierSamples ? " curve segments" : " particles") + "; the lab stays on its own)";
    notes_.push_back(name + ": " + broken_);
  } else {
    notes_.push_back(name + ": cglab's (yours: " + outcome.describe() + ")");
  }
  return std::nullopt;
}

void ParticlesStudent::step(const particles::ParticleParameters& q, const particles::ParticleState& before,
                            particles::ParticleState& after, std::span<const std::uint32_t> emitted) {
  notes_.clear();
  used_ = false;
  if (!broken_.empty()) {
    notes_ = {std::string("euler_step, bounce: ") + broken_};
    return;
  }
  if (!library_->loads()) {
    notes_ = {"euler_step, bounce: cglab's (your library cannot be used: " + library_->load_error() + ")"};
    return;
  }
  if (q.turbulence > 0 || q.push_out) {  // features the exercise's step does not have
    notes_ = {"euler_step, bounce: cglab's (the exercise has no turbulence and no push-out)"};
    return;
  }
  const std::size_t n = before.size();
  particles::ParticleParameters euler = q, obstacles = q;
  euler.obstacles.clear();  // the step alone; bounce is its own function
  obstacles.dt = 0;         // only the obstacles act
  std::vector<double> arguments;
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = exercise::particle_step_arguments(euler, particles::reference_particle(before, i));
    arguments.insert(arguments.end(), a.begin(), a.end());
  }
  const auto stepped = call(kEulerStep, arguments, n);
  if (!stepped) return;
  arguments.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = exercise::particle_step_arguments(obstacles, particle_of(*stepped, i, before.life[i]));
    arguments.insert(arguments.end(), a.begin(), a.end());
  }
  const auto bounced = call(kBounce, arguments, n);
  if (!bounced) return;
  notes_ = {"euler_step: yours", "bounce: yours"};
  used_ = true;
  divergence_.reset();
  std::size_t next_emitted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (next_emitted < emitted.size() && emitted[next_emitted] < i) ++next_emitted;
    if (next_emitted < emitted.size() && emitted[next_emitted] == i) continue;  // cglab's new particle
    const particles::ReferenceParticle start = particles::reference_particle(before, i);
    const particles::ReferenceParticle mine = particle_of(*bounced, i, after.life[i]);
    if (!divergence_) {
      if (auto why = exercise::euler_step_departure(euler, start, slice(*stepped, i)))
        divergence_ = Divergence{i, kNames[kEulerStep], "particle " + std::to_string(i) + ", euler_step: " + *why};
      else if (auto bounce_why =
                   exercise::bounce_departure(obstacles, particle_of(*stepped, i, start.life), slice(*bounced, i)))
        divergence_ = Divergence{i, kNames[kBounce], "particle " + std::to_string(i) + ", bounce: " + *bounce_why};
    }
    after.set_position(i, mine.p);
    after.set_velocity(i, mine.v);
  }
}

}  // namespace cglab

namespace cglab {

void ParticlesStudent::sample_curve(const curves::BezierCurve& curve, int steps) {
  if (steps == sampled_steps_ && curve.points() == sampled_points_ && !curve_note_.empty()) return;
  sampled_points_ = curve.points(), sampled_steps_ = steps;
  samples_.clear();
  curve_divergence_.reset();
  const std::string name = kNames[kBezierSamples];
  const std::size_t dimension = curve.dimension(), segments = curve.segment_count();
  const std::size_t values = (std::size_t(steps) + 1) * dimension * segments;
  if (!broken_.empty()) {
    curve_note_ = name + ": " + broken_;
    return;
  }
  if (!library_->loads()) {
    curve_note_ = name + ": cglab's (your library cannot be used: " + library_->load_error() + ")";
    return;
  }
  if (values > kMaxCurveValues) {
    curve_note_ = name + ": cglab's (" + std::to_string(values) +
                  " values for this t-increment; the lab asks for at most " + std::to_string(kMaxCurveValues) + ")";
    return;
  }
  std::vector<double> arguments;
  for (std::size_t g = 0; g < segments; ++g) {
    const auto a = exercise::bezier_arguments(curve.geometry(g), steps);
    arguments.insert(arguments.end(), a.begin(), a.end());
  }
  const std::size_t notes_before = notes_.size();  // call() notes why not in the step's notes
  const auto out = call(kBezierSamples, arguments, segments, values / segments);
  if (!out) {
    curve_note_ = notes_.size() > notes_before ? notes_.back() : name + ": cglab's";
    notes_.resize(notes_before);
    return;
  }
  curve_note_ = name + ": yours";
  samples_ = *out;
  sample_dimension_ = dimension;
  const std::size_t per_segment = values / segments;
  for (std::size_t g = 0; g < segments && !curve_divergence_; ++g) {
    const std::vector<double> mine(samples_.begin() + std::ptrdiff_t(g * per_segment),
                                   samples_.begin() + std::ptrdiff_t((g + 1) * per_segment));
    if (auto departure = exercise::bezier_departure(curve.geometry(g), steps, mine)) {
      const auto reference = exercise::bezier_reference_samples(curve.geometry(g), steps);
      const auto row = [&](const std::vector<double>& v) {
        return std::vector<double>(v.begin() + std::ptrdiff_t(std::size_t(departure->sample) * dimension),
                                   v.begin() + std::ptrdiff_t(std::size_t(departure->sample + 1) * dimension));
      };
      curve_divergence_ = CurveDivergence{g, departure->sample,
                                          "segment " + std::to_string(g) + ", " + name + ": " + departure->message,
                                          row(mine), row(reference)};
    }
  }
}

std::span<const double> ParticlesStudent::curve_value(std::size_t segment, int step) const {
  const std::size_t per_segment = (std::size_t(sampled_steps_) + 1) * sample_dimension_;
  const std::size_t at = segment * per_segment + std::size_t(step) * sample_dimension_;
  if (samples_.empty() || step < 0 || step > sampled_steps_ || at + sample_dimension_ > samples_.size()) return {};
  return {samples_.data() + at, sample_dimension_};
}

}  // namespace cglab
