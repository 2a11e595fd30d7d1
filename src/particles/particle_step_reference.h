// One particle's step written plainly, to be read first: the contract's step (CONTRACTS.md
// "Particles", "One step, for every particle, in this order"; Assignment 5 Part I) with Vec3d
// arithmetic — d and n computed and normalised, v_n and v_t formed as the spec writes them, one
// particle at a time. particle_step.h is the same step made fast (blocked structure-of-arrays
// loops without branches or square roots, vectorised) and is tested equal to this one
// (tests/particles/particle_step_test.cpp, particles_command_test.cpp).
#pragma once

#include "core/math/vec.h"
#include "particles/particle_parameters.h"

namespace cglab::particles {

struct ReferenceParticle {
  Vec3d p, v;
  double mass = 1;
  int life = 100;
};

// Forces, Euler, the obstacles in order, life − 1: everything but the re-emission, which draws
// random numbers (emission.h) and is decided by due_for_reemission.
ReferenceParticle reference_step(const ParticleParameters& q, ReferenceParticle s);

// Whether a stepped particle is re-emitted: life used up, farther than `far` from the origin, or
// closer than `near` to the attractor.
bool due_for_reemission(const ParticleParameters& q, const ReferenceParticle& s);

}  // namespace cglab::particles
