// The particle inspector: pick one particle and see why it moves as it does —
// the forces on it now (attractor k1·m·d/r², drag −k2(v − v_wind)), its velocity split into v_n and
// v_t at its last bounce with the restitution applied, and its trail (its positions over the last
// N steps). Every number comes from particles::explain_step, the plain reference step that the
// simulation's fast step is tested equal to (particles/particle_step_reference.h). GL-free.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>

#include "labs/particles/model/particles_camera.h"
#include "particles/particle_parameters.h"
#include "particles/particle_state.h"
#include "particles/particle_step_reference.h"

namespace cglab {

class ParticleInspector {
 public:
  // The particle nearest the ray within max_angle radians of it (as seen from the ray's origin,
  // in front of it), or -1.
  static int pick(const particles::ParticleState& state, const Ray& ray, double max_angle);
  // The first particle (lowest index) whose next step bounces off an obstacle, or -1: the key's
  // pick, so a bounce is shown at once.
  static int about_to_bounce(const particles::ParticleParameters& parameters, const particles::ParticleState& state);

  // Follows particle `index` (-1: none) from now: the trail and the last bounce start afresh.
  void follow(int index);
  int index() const { return index_; }
  bool following(const particles::ParticleState& state) const {
    return index_ >= 0 && static_cast<std::size_t>(index_) < state.size();
  }

  // Around each simulation step: before() with the state and parameters the step will use (its
  // bounces are recorded), after() with the stepped state and the re-emitted indices.
  void before(const particles::ParticleParameters& parameters, const particles::ParticleState& state);
  void after(const particles::ParticleState& state, std::span<const std::uint32_t> emitted);

  // Its step from the current state under `parameters`: the forces on it now.
  std::optional<particles::StepExplanation> explain(const particles::ParticleParameters& parameters,
                                                    const particles::ParticleState& state) const;
  // The bounce of its most recent step that bounced (since it was picked or re-emitted).
  const std::optional<particles::Bounce>& last_bounce() const { return last_bounce_; }
  int steps_since_bounce() const { return steps_since_bounce_; }
  // Oldest first, the current position last; at most trail_length + 1 points.
  const std::deque<Vec3d>& trail() const { return trail_; }
  int trail_length = 64;
  int reemissions() const { return reemissions_; }

 private:
  int index_ = -1;
  std::deque<Vec3d> trail_;
  std::optional<particles::Bounce> last_bounce_;
  int steps_since_bounce_ = 0;
  int reemissions_ = 0;
};

}  // namespace cglab
