// See particle_step_reference.h. The contract's words are quoted where the code does what they say.
#include "particles/particle_step_reference.h"

#include "particles/wind_field.h"

namespace cglab::particles {

ReferenceParticle reference_particle(const ParticleState& state, std::size_t i) {
  return {state.position(i), state.velocity(i), state.mass[i], state.life[i]};
}

StepExplanation explain_step(const ParticleParameters& q, const ReferenceParticle& s) {
  StepExplanation e;
  // "a = k1·d/r² − (k2/m)(v − v_wind) from the old state (d unit vector to the attractor, r its
  // distance)"; a particle exactly at the attractor has no d and feels no attractor force. The spec
  // writes the force f = k1·m·d/r² − k2·(v − v_wind) and a = f/m. With the graduate feature on,
  // v_wind is the turbulent field at the old p (wind_field.h).
  e.to_attractor = q.attractor - s.p;
  const double r = e.r = length(e.to_attractor);
  e.attraction = r > 0 ? q.k1 * s.mass * (e.to_attractor / r) / (r * r) : Vec3d{};
  e.wind = wind_at(q.wind, q.turbulence, q.turbulence_scale, s.p);
  e.drag = -q.k2 * (s.v - e.wind);
  e.force = e.attraction + e.drag;
  const Vec3d a = e.acceleration = e.force / s.mass;

  // "p ← p + dt·v and v ← v + dt·a (explicit Euler on the old state)".
  const Vec3d p = s.p + q.dt * s.v;
  Vec3d v = s.v + q.dt * a;

  // "for each obstacle in file order, on the result of the previous one, where |p − c| < R and
  // v·n < 0 (n = unit (p − c)): v ← v_t − restitution·v_n, p unchanged" (push-out: p moves to the
  // sphere's surface along n).
  Vec3d moved = p;
  for (std::size_t i = 0; i < q.obstacles.size(); ++i) {
    const Obstacle& o = q.obstacles[i];
    const double distance = length(moved - o.center);
    if (distance >= o.radius) continue;
    const Vec3d n = (moved - o.center) / distance;
    if (dot(v, n) >= 0) continue;  // already leaving the sphere
    const Vec3d vn = dot(v, n) * n;
    const Vec3d vt = v - vn;
    e.bounces.push_back({static_cast<int>(i), moved, n, v, vn, vt, vt - q.restitution * vn, q.restitution});
    v = e.bounces.back().v_out;
    if (q.push_out) moved = o.center + o.radius * n;
  }

  // "then life ← life − 1".
  e.after = {moved, v, s.mass, s.life - 1};
  return e;
}

ReferenceParticle reference_step(const ParticleParameters& q, ReferenceParticle s) { return explain_step(q, s).after; }

bool due_for_reemission(const ParticleParameters& q, const ReferenceParticle& s) {
  return s.life <= 0 || length(s.p) > q.far || length(s.p - q.attractor) < q.near;
}

}  // namespace cglab::particles
