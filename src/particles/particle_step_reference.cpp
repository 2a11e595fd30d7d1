// See particle_step_reference.h. The contract's words are quoted where the code does what they say.
#include "particles/particle_step_reference.h"

#include "particles/wind_field.h"

namespace cglab::particles {

ReferenceParticle reference_step(const ParticleParameters& q, ReferenceParticle s) {
  // "a = k1·d/r² − (k2/m)(v − v_wind) from the old state (d unit vector to the attractor, r its
  // distance)"; a particle exactly at the attractor has no d and feels no attractor force. The spec
  // writes the force f = k1·m·d/r² − k2·(v − v_wind) and a = f/m. With the graduate feature on,
  // v_wind is the turbulent field at the old p (wind_field.h).
  const Vec3d to_attractor = q.attractor - s.p;
  const double r = length(to_attractor);
  const Vec3d attraction = r > 0 ? q.k1 * s.mass * (to_attractor / r) / (r * r) : Vec3d{};
  const Vec3d wind = wind_at(q.wind, q.turbulence, q.turbulence_scale, s.p);
  const Vec3d force = attraction - q.k2 * (s.v - wind);
  const Vec3d a = force / s.mass;

  // "p ← p + dt·v and v ← v + dt·a (explicit Euler on the old state)".
  const Vec3d p = s.p + q.dt * s.v;
  Vec3d v = s.v + q.dt * a;

  // "for each obstacle in file order, on the result of the previous one, where |p − c| < R and
  // v·n < 0 (n = unit (p − c)): v ← v_t − restitution·v_n, p unchanged" (push-out: p moves to the
  // sphere's surface along n).
  Vec3d moved = p;
  for (const Obstacle& o : q.obstacles) {
    const double distance = length(moved - o.center);
    if (distance >= o.radius) continue;
    const Vec3d n = (moved - o.center) / distance;
    if (dot(v, n) >= 0) continue;  // already leaving the sphere
    const Vec3d vn = dot(v, n) * n;
    const Vec3d vt = v - vn;
    v = vt - q.restitution * vn;
    if (q.push_out) moved = o.center + o.radius * n;
  }

  // "then life ← life − 1".
  return {moved, v, s.mass, s.life - 1};
}

bool due_for_reemission(const ParticleParameters& q, const ReferenceParticle& s) {
  return s.life <= 0 || length(s.p) > q.far || length(s.p - q.attractor) < q.near;
}

}  // namespace cglab::particles
