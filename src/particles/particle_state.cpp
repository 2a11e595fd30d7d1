// See particle_state.h.
#include "particles/particle_state.h"

#include <cmath>

namespace cglab::particles {

void ParticleState::resize(std::size_t n) {
  id.resize(n);
  for (auto* a : {&px, &py, &pz, &vx, &vy, &vz, &mass}) a->resize(n);
  life.resize(n);
}

ParticleStatistics compute_statistics(const ParticleState& s) {
  ParticleStatistics st;
  st.count = s.size();
  double speed = 0, energy = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    speed += std::sqrt(v2);
    energy += 0.5 * s.mass[i] * v2;
  }
  if (st.count) st.mean_speed = speed / static_cast<double>(st.count);
  st.kinetic_energy = energy;
  return st;
}

}  // namespace cglab::particles
