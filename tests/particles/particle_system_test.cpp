// The whole system: seeds reproducible byte for byte (and independent of the thread count),
// different seeds differ, extreme parameters stay finite, and resizing keeps particles.
#include <gtest/gtest.h>

#include <cmath>

#include "particles/particle_system.h"
#include "particles/state_csv.h"

namespace cglab::particles {
namespace {

std::string run(const ParticleParameters& q, std::uint64_t seed, int threads, int steps) {
  ParticleSystem system(q, seed, threads);
  for (int i = 0; i < steps; ++i) system.step();
  return format_state_csv(system.state());
}

TEST(particles_system, SameSeedGivesTheSameBytesWhateverTheThreadCount) {
  ParticleParameters q;
  q.count = 3 * static_cast<long long>(kChunkParticles) + 123;  // several parallel chunks
  q.life_min = 5, q.life_max = 30;                              // plenty of re-emission
  const std::string one = run(q, 77, 1, 25);
  EXPECT_EQ(one, run(q, 77, 1, 25));
  EXPECT_EQ(one, run(q, 77, 3, 25));
  EXPECT_EQ(one, run(q, 77, 0, 25));
  EXPECT_NE(one, run(q, 78, 1, 25));
}

bool all_finite(const ParticleState& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!is_finite(s.position(i)) || !is_finite(s.velocity(i)) || !std::isfinite(s.mass[i]) || s.life[i] < 1) return false;
  return true;
}

TEST(particles_system, ExtremeParametersStayFinite) {
  ParticleParameters base;
  base.count = 500;
  std::vector<ParticleParameters> cases(6, base);
  cases[0].dt = 1e6;
  cases[1].k1 = 1e300;
  cases[2].k2 = 1e300, cases[2].dt = 1.0;
  cases[3].obstacles = {{base.emitter, 5.0}, {base.emitter + Vec3d(0.1, 0, 0), 0.3}};  // contain the emitter
  cases[3].push_out = true;
  cases[4].attractor = base.emitter;  // particles born on the attractor (r = 0)
  cases[4].near = 0;
  cases[5].dt = 1e300, cases[5].velocity = {1e300, -1e300, 1e300}, cases[5].restitution = 1e6;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    ParticleSystem system(cases[c], 3);
    for (int i = 0; i < 20; ++i) {
      system.step();
      ASSERT_TRUE(all_finite(system.state())) << "case " << c << " step " << i;
    }
  }
}

TEST(particles_system, ResizeKeepsExistingParticlesAndGivesNewIds) {
  ParticleParameters q;
  q.count = 10;
  ParticleSystem system(q, 1);
  system.step();
  const Vec3d p3 = system.state().position(3);
  system.resize(15);
  EXPECT_EQ(system.state().size(), 15u);
  EXPECT_EQ(system.state().position(3), p3);
  EXPECT_EQ(system.state().id[14], 14);
  EXPECT_EQ(system.state().position(14), q.emitter);
  system.resize(4);
  EXPECT_EQ(system.state().size(), 4u);
}

TEST(particles_system, StatisticsMatchTheirDefinitions) {
  ParticleState s;
  s.resize(2);
  s.set_velocity(0, {3, 4, 0}), s.mass[0] = 2;
  s.set_velocity(1, {0, 0, 1}), s.mass[1] = 4;
  const ParticleStatistics st = compute_statistics(s);
  EXPECT_EQ(st.count, 2u);
  EXPECT_DOUBLE_EQ(st.mean_speed, 3.0);
  EXPECT_DOUBLE_EQ(st.kinetic_energy, 0.5 * 2 * 25 + 0.5 * 4 * 1);
}

}  // namespace
}  // namespace cglab::particles
