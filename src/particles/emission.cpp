// See emission.h.
#include "particles/emission.h"

#include <algorithm>

namespace cglab::particles {

namespace {

// Uniform in the unit ball by rejection from the cube (exact distribution, portable).
Vec3d uniform_in_ball(Rng& rng) {
  for (;;) {
    const Vec3d v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (dot(v, v) <= 1.0) return v;
  }
}

}  // namespace

void emit_particle(const ParticleParameters& p, Rng& rng, ParticleState& s, std::size_t i, int life_lo) {
  s.set_position(i, p.emitter);
  s.set_velocity(i, p.velocity + p.velocity_spread * uniform_in_ball(rng));
  s.mass[i] = p.mass * rng.uniform(1.0 - p.mass_spread, 1.0 + p.mass_spread);
  const int lo = std::max(1, std::min(life_lo, p.life_max));
  s.life[i] = static_cast<std::int32_t>(rng.integer(lo, std::max(lo, p.life_max)));
}

ParticleState emit_initial(const ParticleParameters& p, Rng& rng, std::size_t count) {
  ParticleState s;
  s.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    s.id[i] = static_cast<std::int64_t>(i);
    emit_particle(p, rng, s, i, 1);
    s.set_position(i, p.emitter + p.start_radius * uniform_in_ball(rng));
  }
  return s;
}

}  // namespace cglab::particles
