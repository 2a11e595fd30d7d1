// The whole system: seeds reproducible byte for byte (and independent of the thread count),
// different seeds differ, extreme parameters stay finite, resizing keeps particles, the initial
// particles are uniform in the start ball and re-emission is at the emitter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/thread_pool.h"
#include "particles/particle_system.h"
#include "particles/state_csv.h"

namespace cglab::particles {
namespace {

std::string run(const ParticleParameters& q, std::uint64_t seed, int threads, int steps) {
  ParticleSystem system(q, seed, threads, &shared_thread_pool());
  for (int i = 0; i < steps; ++i) system.step();
  return format_state_csv(system.state());
}

TEST(ParticlesSystem, SameSeedGivesTheSameBytesWhateverTheThreadCount) {
  ParticleParameters q;
  q.count = 3 * static_cast<long long>(kChunkParticles) + 123;  // several parallel chunks
  q.life_min = 5, q.life_max = 30;                              // plenty of re-emission
  const std::string one = run(q, 77, 1, 25);
  EXPECT_EQ(one, run(q, 77, 1, 25));
  EXPECT_EQ(one, run(q, 77, 3, 25));
  EXPECT_EQ(one, run(q, 77, 0, 25));
  EXPECT_NE(one, run(q, 78, 1, 25));
}

// The lab's system runs on the app's pool (LabContext::pool): lent a pool, it grows it to the
// threads asked for, starts none of its own, gives the same bytes, and a smaller thread count
// later uses fewer of the pool's threads without shrinking it.
TEST(ParticlesSystem, LentPoolGrowsToTheThreadsAskedAndGivesTheSameBytes) {
  ParticleParameters q;
  q.count = 2 * static_cast<long long>(kChunkParticles) + 7;
  q.life_min = 5, q.life_max = 30;
  ThreadPool pool(1);
  ParticleSystem system(q, 91, 3, &pool);
  EXPECT_EQ(pool.size(), 3);
  EXPECT_EQ(system.threads(), 3);
  EXPECT_EQ(system.pool(), &pool);
  for (int i = 0; i < 10; ++i) system.step();
  system.set_threads(1);
  EXPECT_EQ(system.threads(), 1);
  EXPECT_EQ(pool.size(), 3);
  for (int i = 0; i < 10; ++i) system.step();
  EXPECT_EQ(format_state_csv(system.state()), run(q, 91, 1, 20));
}

// Without a lent pool the system runs on the calling thread alone and keeps no threads of its
// own: no pool, one thread whatever was asked, the same bytes as a run on a pool.
TEST(ParticlesSystem, WithoutAPoolRunsOnTheCallingThreadAlone) {
  ParticleParameters q;
  q.count = 2 * static_cast<long long>(kChunkParticles) + 7;
  q.life_min = 5, q.life_max = 30;
  ParticleSystem system(q, 91, 4);
  EXPECT_EQ(system.pool(), nullptr);
  EXPECT_EQ(system.threads(), 1);
  for (int i = 0; i < 20; ++i) system.step();
  EXPECT_EQ(format_state_csv(system.state()), run(q, 91, 3, 20));
}

bool all_finite(const ParticleState& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!is_finite(s.position(i)) || !is_finite(s.velocity(i)) || !std::isfinite(s.mass[i]) || s.life[i] < 1)
      return false;
  return true;
}

TEST(ParticlesSystem, ExtremeParametersStayFinite) {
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

TEST(ParticlesSystem, ResizeKeepsExistingParticlesAndGivesNewIds) {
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

// Kolmogorov–Smirnov distance between the sample (sorted here) and the uniform distribution on [0, 1].
double ks_distance_from_uniform(std::vector<double> sample) {
  std::sort(sample.begin(), sample.end());
  const double n = static_cast<double>(sample.size());
  double d = 0;
  for (std::size_t i = 0; i < sample.size(); ++i)
    d = std::max(
        {d, std::abs(static_cast<double>(i + 1) / n - sample[i]), std::abs(sample[i] - static_cast<double>(i) / n)});
  return d;
}

// The initial particles are uniform in the ball of radius start_radius around the
// emitter. For a uniform ball, (r/R)³ is uniform on [0, 1], and the direction is uniform on the
// sphere: its z component uniform on [−1, 1] (Archimedes) and its azimuth uniform, independent of r.
// KS bound 1.95/√n is the 0.1 % critical value; the seed is fixed, so the test is deterministic.
TEST(ParticlesSystem, InitialPositionsAreUniformInTheStartBallAroundTheEmitter) {
  ParticleParameters q;
  q.count = 100000;
  q.start_radius = 1.5;
  q.emitter = {1, -2, 0.5};
  const ParticleSystem system(q, 5);
  const ParticleState& s = system.state();
  ASSERT_EQ(s.size(), 100000u);
  std::vector<double> radius_cubed, z, azimuth;
  Vec3d direction_sum;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3d d = s.position(i) - q.emitter;
    const double r = length(d);
    ASSERT_LE(r, q.start_radius * (1 + 1e-12)) << i;
    ASSERT_GT(r, 0) << i;
    radius_cubed.push_back(std::pow(r / q.start_radius, 3));
    z.push_back((d.z / r + 1) / 2);
    azimuth.push_back((std::atan2(d.y, d.x) + std::numbers::pi) / (2 * std::numbers::pi));
    direction_sum += d / r;
  }
  const double bound = 1.95 / std::sqrt(100000.0);
  EXPECT_LT(ks_distance_from_uniform(radius_cubed), bound);
  EXPECT_LT(ks_distance_from_uniform(z), bound);
  EXPECT_LT(ks_distance_from_uniform(azimuth), bound);
  // Each component of a uniform direction has variance 1/3: the mean of n is within 5 sd of 0.
  EXPECT_LT(length(direction_sum / 100000.0), 5 * std::sqrt(1.0 / (3 * 100000.0)));
}

TEST(ParticlesSystem, StartRadiusZeroStartsAtTheEmitterAndReEmissionIsAlwaysThere) {
  ParticleParameters q;
  q.count = 1000;
  q.start_radius = 0;
  const ParticleSystem at_emitter(q, 9);
  for (std::size_t i = 0; i < at_emitter.state().size(); ++i) ASSERT_EQ(at_emitter.state().position(i), q.emitter) << i;
  // Spread start, but every particle lives one step: all are re-emitted exactly at the emitter.
  q.start_radius = 2;
  q.life_min = q.life_max = 1;
  ParticleSystem system(q, 9);
  EXPECT_NE(system.state().position(0), q.emitter);
  system.step();
  ASSERT_EQ(system.last_emitted().size(), 1000u);
  for (std::size_t i = 0; i < system.state().size(); ++i) ASSERT_EQ(system.state().position(i), q.emitter) << i;
}

TEST(ParticlesSystem, StatisticsMatchTheirDefinitions) {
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
