// Everything that defines a particle run (Assignment 5 Part I/II; docs/reference.md, "Particles"): the
// physics constants, the attractor, the emitter and its randomised ejection, the re-emission
// distances and the spherical obstacles. The defaults below are the documented defaults of
// `cglab particles run` and of the lab (assets/particles/default.config lists them all).
#pragma once

#include <cstdint>
#include <vector>

#include "core/math/vec.h"

namespace cglab::particles {

struct Obstacle {
  Vec3d center;
  double radius = 1;
};

// The most particles a run holds (`count`, and the rows of a state CSV).
constexpr long long kMaxParticleCount = 50000000;
// What one particle costs at most, for the memory budget (core/memory_budget.h): its state and
// emission bookkeeping while it is simulated (kParticleBytes), and its line of the state CSV
// written at the end (kParticleCsvBytes: nine %.17g fields and the string's growth).
constexpr std::uint64_t kParticleBytes = 96, kParticleCsvBytes = 200;

// The four spheres of the default scene (and of `cglab bench particles`).
std::vector<Obstacle> default_obstacles();

struct ParticleParameters {
  // Motion (the contract's keys).
  double dt = 0.02;           // time step Δ of explicit Euler
  double restitution = 0.6;   // c in v ← v_t − c·v_n
  double k1 = 30.0;           // attractor strength: a = k1·d/r²
  double k2 = 0.3;            // viscous drag: a = −(k2/m)(v − v_wind)
  Vec3d wind{0.0, 0.0, 0.0};  // v_wind
  Vec3d attractor{2.0, 1.5, 0.0};
  Vec3d emitter{-2.0, 0.0, 0.0};
  long long count = 10000;  // particles emitted at the start (ignored with --state-in)
  double near = 0.25;       // re-emit closer than this to the attractor
  double far = 20.0;        // re-emit farther than this from the origin
  bool push_out = false;    // on a collision also move p to the sphere's surface (off: contract)
  // Graduate feature (wind_field.h): v_wind becomes v_wind + turbulence·ABC(p / turbulence_scale).
  double turbulence = 0.0;
  double turbulence_scale = 0.8;
  std::vector<Obstacle> obstacles = default_obstacles();

  // Emission ("random velocity, mass and life"): a particle is emitted exactly at the emitter with
  //   velocity = `velocity` + a vector uniform in the ball of radius `velocity_spread`,
  //   mass     = `mass` · uniform[1 − mass_spread, 1 + mass_spread),
  //   life     = integer uniform in [life_min, life_max] steps.
  // The initial particles get life uniform in [1, life_max] instead, so that they do not all die
  // on the same step and the emitter settles into a steady stream, and they start spread out
  // ("reasonable randomized p"): uniformly in the ball of radius `start_radius` around
  // the emitter (0: at the emitter). Re-emission is always exactly at the emitter.
  double start_radius = 1.0;
  Vec3d velocity{2.5, 3.0, 0.0};
  double velocity_spread = 1.2;
  double mass = 1.0;
  double mass_spread = 0.5;
  int life_min = 150;
  int life_max = 450;
};

}  // namespace cglab::particles
