// Test helper: the contract's step for one particle written the plain way (Vec3d arithmetic, the
// normal n computed and normalised, v_n and v_t formed as in the spec), independently of the
// library's branch-free, square-root-free blocked loops.
#pragma once

#include <cmath>

#include "particles/particle_parameters.h"
#include "particles/wind_field.h"

namespace cglab::particles::testing {

struct ReferenceParticle {
  Vec3d p, v;
  double mass = 1;
  int life = 100;
};

inline ReferenceParticle reference_step(const ParticleParameters& q, ReferenceParticle s) {
  const Vec3d to_attractor = q.attractor - s.p;
  const double r = length(to_attractor);
  const Vec3d d = to_attractor / r;
  const Vec3d wind = wind_at(q.wind, q.turbulence, q.turbulence_scale, s.p);
  const Vec3d force = q.k1 * s.mass * d / (r * r) - q.k2 * (s.v - wind);  // the spec's f
  const Vec3d a = force / s.mass;
  const Vec3d p = s.p + q.dt * s.v;
  Vec3d v = s.v + q.dt * a;
  for (const Obstacle& o : q.obstacles) {
    if (length(p - o.center) < o.radius) {
      const Vec3d n = (p - o.center) / length(p - o.center);
      if (dot(v, n) < 0) {
        const Vec3d vn = dot(v, n) * n;
        const Vec3d vt = v - vn;
        v = vt - q.restitution * vn;
      }
    }
  }
  return {p, v, s.mass, s.life - 1};
}

}  // namespace cglab::particles::testing
