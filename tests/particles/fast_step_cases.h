// The hard cases on which a fast form of the particle step (particle_step.h: the native AVX-512
// pass, the page's two-lane pass) must give the passes' bits: bounces in both collision modes,
// particles at the attractor, states that overflow to inf and NaN, and ranges of every length at
// every offset, stepped a few times.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "core/rng.h"
#include "particles/particle_step.h"
#include "particles/particle_step_reference.h"

namespace cglab::particles {

using StepForm = std::function<void(const ParticleParameters&, ParticleState&, std::size_t, std::size_t,
                                    std::vector<std::uint32_t>&)>;

inline ParticleState state_of(const std::vector<ReferenceParticle>& ps) {
  ParticleState s;
  s.resize(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    s.id[i] = static_cast<std::int64_t>(i);
    s.set_position(i, ps[i].p);
    s.set_velocity(i, ps[i].v);
    s.mass[i] = ps[i].mass;
    s.life[i] = ps[i].life;
  }
  return s;
}

// Steps one state with `fast` and a copy with `passes`, over the same splits into ranges, and
// expects the same bits in every array and the same particles listed for re-emission.
inline void expect_fast_form_equals_passes(const StepForm& fast, const StepForm& passes) {
  for (const bool push_out : {false, true}) {
    ParticleParameters q;
    q.dt = 0.02, q.restitution = 0.7, q.k1 = 3.5, q.k2 = 0.8;
    q.wind = {0.3, -0.2, 0.5};
    q.attractor = {1.0, 2.0, -1.0};
    q.push_out = push_out, q.near = 0.2, q.far = 40;
    q.obstacles = {{{0, 0, 0}, 1.0}, {{0.5, 0, 0}, 1.0}, {{-0.5, 0.5, 0.2}, 0.6}};
    Rng rng(push_out ? 77 : 78);
    std::vector<ReferenceParticle> ps;
    for (int i = 0; i < 3001; ++i) {
      ReferenceParticle p{{rng.uniform(-2, 2.5), rng.uniform(-1.5, 2.5), rng.uniform(-1.5, 1.5)},
                          {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)},
                          rng.uniform(0.5, 2.0),
                          static_cast<int>(rng.integer(-1, 40))};
      if (i % 97 == 5) p.p = q.attractor;              // no direction to the attractor
      if (i % 101 == 7) p.v = {1e200, -1e200, 1e200};  // |v|² overflows to inf
      if (i % 103 == 9) p.p = {1e300, 0, 0};           // beyond `far`, |p|² = inf
      if (i % 107 == 11) p.v.y = std::nan("");         // a NaN state is re-emitted
      if (i % 109 == 13) p.mass = 1e-300;              // k2/m overflows
      ps.push_back(p);
    }
    int bounced = 0;  // the first step's bounces, so that the masked response is exercised
    for (const ReferenceParticle& p : ps) bounced += !explain_step(q, p).bounces.empty();
    EXPECT_GT(bounced, 150);
    ParticleState a = state_of(ps), b = state_of(ps);
    std::size_t emitted = 0;
    for (int step = 0; step < 4; ++step) {
      std::vector<std::uint32_t> emit_a, emit_b;
      for (std::size_t begin = 0, length = 1; begin < ps.size(); begin += length, length = length % 29 + 3) {
        const std::size_t end = std::min(ps.size(), begin + length);
        fast(q, a, begin, end, emit_a);
        passes(q, b, begin, end, emit_b);
      }
      EXPECT_EQ(emit_a, emit_b) << "step " << step;
      emitted += emit_b.size();
      for (const auto member : {&ParticleState::px, &ParticleState::py, &ParticleState::pz, &ParticleState::vx,
                                &ParticleState::vy, &ParticleState::vz}) {
        const std::vector<double>& x = a.*member;
        const std::vector<double>& y = b.*member;
        ASSERT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double))) << "step " << step;
      }
      EXPECT_EQ(a.life, b.life);
    }
    EXPECT_GT(emitted, 300u);  // particles do die, leave and overflow
  }
}

}  // namespace cglab::particles
