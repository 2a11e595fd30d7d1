// Randomised emission at the emitter (Assignment 5 Part I "Creating particles", Part II lifetime
// 1), and the initial state spread around it: velocity, mass, life (and the initial
// position) drawn from the seeded generator in a fixed order, so the same seed
// gives the same particles byte for byte on every machine and thread count.
#pragma once

#include <cstddef>

#include "core/rng.h"
#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab::particles {

// Emits particle i in place (its id is kept) with a life uniform in [life_lo, parameters.life_max].
void emit_particle(const ParticleParameters& parameters, Rng& rng, ParticleState& state, std::size_t i, int life_lo);

// A fresh state of `count` particles, ids 0 … count-1, initial lives uniform in [1, life_max],
// positions uniform in the ball of radius parameters.start_radius around the emitter (each
// particle's velocity, mass and life are drawn first, then its position).
ParticleState emit_initial(const ParticleParameters& parameters, Rng& rng, std::size_t count);

}  // namespace cglab::particles
