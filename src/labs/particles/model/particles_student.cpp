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

constexpr int kEulerStep = 0, kBounce = 1;  // exercise_functions(particles) order
constexpr const char* kNames[] = {"euler_step", "bounce"};
constexpr std::size_t kValuesPerParticle = 7;   // p, v, mass
constexpr long long kFrameMilliseconds = 2000;  // one frame's two calls together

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
                                                          std::size_t count) {
  const std::string name = kNames[function];
  exercise::CallOutcome outcome =
      library_->call_batch(function, int(count), arguments, exercise::monotonic_ms() + kFrameMilliseconds);
  const bool finite =
      std::all_of(outcome.values.begin(), outcome.values.end(), [](double v) { return std::isfinite(v); });
  if (outcome.done() && finite && outcome.values.size() == count * kValuesPerParticle) return outcome.values;
  using Kind = exercise::CallOutcome::Kind;
  if (outcome.kind == Kind::missing) {
    notes_.push_back(name + ": cglab's (not in your library)");
  } else if (outcome.done()) {
    broken_ = "cglab's (yours returned NaN; the lab stays on its own)";
    notes_.push_back(name + ": " + broken_);
  } else if (outcome.kind == Kind::crashed || outcome.kind == Kind::timed_out || outcome.kind == Kind::invalid) {
    // Not tried again on every frame: the lab stays on the reference.
    broken_ = "cglab's (yours " + outcome.describe() + " in a step of " + std::to_string(count) +
              " particles; the lab stays on its own)";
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
