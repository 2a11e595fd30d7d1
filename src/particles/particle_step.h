// One simulation step of a range of particles, exactly in the contract's order (docs/reference.md
// "Particles"; Assignment 5 Part I "Particle motion", "Collision Detection/Response",
// "Nonpenetration Constraints", Part II lifetime):
//   1. a = k1·d/r² − (k2/m)(v − v_wind) from the old state (d unit vector to the attractor, r its
//      distance; a particle exactly at the attractor feels no attractor force);
//   2. p ← p + dt·v, v ← v + dt·a (explicit Euler on the old state);
//   3. for each obstacle in order, on the result of the previous one: where |p − c| < R and
//      v·n < 0 (n = unit(p − c)), v ← v_t − c·v_n (= v − (1 + c)(v·n)n); p moves to the surface only
//      in push-out mode;
//   (with the graduate feature on, v_wind is the field of wind_field.h at the old p);
//   4. life ← life − 1; a particle with life ≤ 0, farther than `far` from the origin, closer than
//      `near` to the attractor — or whose state overflowed to inf/NaN under extreme parameters —
//      is listed for re-emission (the caller re-emits in index order, so results do not depend on
//      how the range was split among threads).
// Two forms, the same bits. The portable one (step_range_passes) runs over blocks of particles held
// in L1 cache, branch-free, so the compiler vectorises each pass (forces + Euler, one pass per
// obstacle, lifetimes). On x86-64 CPUs with AVX-512, step_range runs the whole step in one pass
// over the particles instead, eight at a time in registers, so the memory streams while it
// computes (docs/particles.md, "Performance"). Read particle_step_reference.h first: the same step
// for one particle, written plainly; the tests hold both forms equal to it and to each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab::particles {

// Steps particles [begin, end) and appends the indices due for re-emission to `to_emit`.
void step_range(const ParticleParameters& parameters, ParticleState& state, std::size_t begin, std::size_t end,
                std::vector<std::uint32_t>& to_emit);

// The same step by the blocked passes alone, on every CPU: what step_range runs where the CPU has
// no AVX-512 (and the browser), and for its last few particles and the turbulent wind.
void step_range_passes(const ParticleParameters& parameters, ParticleState& state, std::size_t begin, std::size_t end,
                       std::vector<std::uint32_t>& to_emit);

}  // namespace cglab::particles
