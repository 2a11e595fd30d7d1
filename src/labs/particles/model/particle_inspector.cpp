// See particle_inspector.h.
#include "labs/particles/model/particle_inspector.h"

#include <cmath>

namespace cglab {

int ParticleInspector::pick(const particles::ParticleState& state, const Ray& ray, double max_angle) {
  int best = -1;
  double best_sine = std::sin(max_angle);
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Vec3d to = state.position(i) - ray.origin;
    const double along = dot(to, ray.direction), distance = length(to);
    if (along <= 0 || distance <= 0) continue;
    // The sine of the angle between the ray and the particle, seen from the eye.
    const double sine = length(cross(to, ray.direction)) / distance;
    if (sine < best_sine) best_sine = sine, best = static_cast<int>(i);
  }
  return best;
}

int ParticleInspector::about_to_bounce(const particles::ParticleParameters& parameters,
                                       const particles::ParticleState& state) {
  for (std::size_t i = 0; i < state.size(); ++i)
    if (!particles::explain_step(parameters, particles::reference_particle(state, i)).bounces.empty())
      return static_cast<int>(i);
  return -1;
}

void ParticleInspector::follow(int index) {
  index_ = index;
  trail_.clear();
  last_bounce_.reset();
  steps_since_bounce_ = 0;
  reemissions_ = 0;
}

void ParticleInspector::before(const particles::ParticleParameters& parameters, const particles::ParticleState& state) {
  if (!following(state)) return;
  const auto i = static_cast<std::size_t>(index_);
  if (trail_.empty()) trail_.push_back(state.position(i));
  const auto step = particles::explain_step(parameters, particles::reference_particle(state, i));
  ++steps_since_bounce_;
  if (!step.bounces.empty()) last_bounce_ = step.bounces.back(), steps_since_bounce_ = 0;
}

void ParticleInspector::after(const particles::ParticleState& state, std::span<const std::uint32_t> emitted) {
  if (!following(state)) return;
  for (const std::uint32_t i : emitted)
    if (static_cast<int>(i) == index_) {
      // Re-emitted at the emitter: a new particle in the same slot; its trail starts there.
      trail_.clear();
      last_bounce_.reset();
      ++reemissions_;
      break;
    }
  trail_.push_back(state.position(static_cast<std::size_t>(index_)));
  while (trail_.size() > static_cast<std::size_t>(trail_length) + 1) trail_.pop_front();
}

std::optional<particles::StepExplanation> ParticleInspector::explain(const particles::ParticleParameters& parameters,
                                                                     const particles::ParticleState& state) const {
  if (!following(state)) return std::nullopt;
  return particles::explain_step(parameters, particles::reference_particle(state, static_cast<std::size_t>(index_)));
}

}  // namespace cglab
