// The particle state CSV of `cglab particles run --state-in/--state-out` (docs/reference.md
// "Particles"): header `id,px,py,pz,vx,vy,vz,mass,life`, then one particle a line; numbers written
// as %.17g so they round-trip. Reading refuses, with FILE:LINE, a wrong header or field count,
// non-finite or malformed numbers, mass <= 0, a life that is not an integer >= 1, and repeated ids.
#pragma once

#include <string>

#include "particles/particle_parameters.h"
#include "particles/particle_state.h"

namespace cglab::particles {

inline constexpr const char* kStateCsvHeader = "id,px,py,pz,vx,vy,vz,mass,life";

// More than `max_count` rows (the count limit of `count`, kMaxParticleCount) are refused at the
// first row over it; the memory budget is checked as the arrays grow.
ParticleState read_state_csv(const std::string& path, long long max_count = kMaxParticleCount);
ParticleState parse_state_csv(const std::string& name, const std::string& text,
                              long long max_count = kMaxParticleCount);
std::string format_state_csv(const ParticleState& state);

}  // namespace cglab::particles
