// One particle's step written plainly, to be read first: the contract's step (docs/reference.md
// "Particles", "One step, for every particle, in this order"; Assignment 5 Part I) with Vec3d
// arithmetic — d and n computed and normalised, v_n and v_t formed as the spec writes them, one
// particle at a time. particle_step.h is the same step made fast (blocked structure-of-arrays
// loops without branches or square roots, vectorised) and is tested equal to this one
// (tests/particles/particle_step_test.cpp, particles_command_test.cpp).
// explain_step is this step with its intermediate values kept — the forces, and each bounce's
// v_n, v_t and restitution — which the particles lab's inspector shows: the
// numbers a student sees are the ones this step computes.
#pragma once

#include <vector>

#include "core/math/vec.h"
#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab::particles {

struct ReferenceParticle {
  Vec3d p, v;
  double mass = 1;
  int life = 100;
};

// Particle i of a state, as the reference step takes it.
ReferenceParticle reference_particle(const ParticleState& state, std::size_t i);

// One bounce off an obstacle (step 3): the velocity on entry split along the unit normal n into
// v_n = (v·n)n and v_t = v − v_n, and the velocity leaving, v_t − restitution·v_n.
struct Bounce {
  int obstacle = -1;  // index into the parameters' obstacles
  Vec3d position;     // where the particle was tested (after Euler, before any push-out)
  Vec3d normal, v_in, v_n, v_t, v_out;
  double restitution = 0;
};

// One step of one particle with everything it computed on the way.
struct StepExplanation {
  Vec3d to_attractor;           // attractor − p
  double r = 0;                 // |attractor − p|
  Vec3d attraction;             // k1·m·d/r² (0 at the attractor)
  Vec3d wind;                   // v_wind at p (with the turbulent field when on)
  Vec3d drag;                   // −k2·(v − v_wind)
  Vec3d force;                  // attraction + drag
  Vec3d acceleration;           // force / m
  std::vector<Bounce> bounces;  // in obstacle order
  ReferenceParticle after;      // the stepped particle (life − 1, not re-emitted)
};

StepExplanation explain_step(const ParticleParameters& q, const ReferenceParticle& s);

// Forces, Euler, the obstacles in order, life − 1: everything but the re-emission, which draws
// random numbers (emission.h) and is decided by due_for_reemission. explain_step(q, s).after.
ReferenceParticle reference_step(const ParticleParameters& q, ReferenceParticle s);

// Whether a stepped particle is re-emitted: life used up, farther than `far` from the origin, or
// closer than `near` to the attractor.
bool due_for_reemission(const ParticleParameters& q, const ReferenceParticle& s);

}  // namespace cglab::particles
