// Robustness sweep of the particle simulation: the contract's step at extreme but legal
// parameters — a huge time step, a huge attractor strength of either sign, an obstacle that
// contains the emitter, a restitution that multiplies speeds a million-fold, all at once — for
// 10^6 particle-steps each. The state must stay finite throughout (a particle whose motion
// overflows is re-emitted, never left as inf or NaN), masses positive and lives at least 1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "particles/particle_system.h"

namespace cglab::particles {
namespace {

constexpr std::size_t kParticles = 2000;
constexpr int kSteps = 500;  // 10^6 particle-steps

void expect_finite_run(ParticleParameters parameters, const std::string& what) {
  parameters.count = kParticles;
  ParticleSystem system(parameters, 7, 1);
  for (int step = 0; step < kSteps; ++step) {
    system.step();
    const ParticleState& s = system.state();
    ASSERT_EQ(s.size(), kParticles) << what;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool finite = std::isfinite(s.px[i]) && std::isfinite(s.py[i]) && std::isfinite(s.pz[i]) &&
                          std::isfinite(s.vx[i]) && std::isfinite(s.vy[i]) && std::isfinite(s.vz[i]);
      ASSERT_TRUE(finite) << what << ": particle " << i << " after step " << step + 1 << " at (" << s.px[i] << ", "
                          << s.py[i] << ", " << s.pz[i] << ") velocity (" << s.vx[i] << ", " << s.vy[i] << ", "
                          << s.vz[i] << ")";
      ASSERT_TRUE(s.mass[i] > 0 && std::isfinite(s.mass[i])) << what << ": mass " << s.mass[i];
      ASSERT_GE(s.life[i], 1) << what;
    }
  }
}

TEST(RobustnessParticles, HugeTimeStepStaysFinite) {
  ParticleParameters p;
  p.dt = 1e6;
  expect_finite_run(p, "dt = 1e6");
  p.dt = 1e300;
  expect_finite_run(p, "dt = 1e300");
}

TEST(RobustnessParticles, HugeAttractorStrengthStaysFinite) {
  ParticleParameters p;
  p.k1 = 1e300;
  expect_finite_run(p, "k1 = 1e300");
  p.k1 = -1e300;
  expect_finite_run(p, "k1 = -1e300");
  p.k1 = 1e12;
  p.near = 0;  // nothing re-emits a particle that reaches the attractor itself
  expect_finite_run(p, "k1 = 1e12, near = 0");
}

TEST(RobustnessParticles, ObstacleContainingTheEmitterStaysFinite) {
  ParticleParameters p;
  p.obstacles = {{p.emitter, 1.0}, {p.emitter, 1e-300}, {p.emitter + Vec3d(0.1, 0, 0), 1e6}};
  expect_finite_run(p, "obstacles around the emitter");
  p.push_out = true;
  expect_finite_run(p, "obstacles around the emitter, push-out");
}

TEST(RobustnessParticles, EverythingExtremeAtOnceStaysFinite) {
  ParticleParameters p;
  p.dt = 1e3;
  p.k1 = 1e200;
  p.k2 = 1e200;
  p.restitution = 1e6;
  p.far = 1e300;
  p.near = 0;
  p.wind = {1e300, -1e300, 1e300};
  p.mass = 1e-300;
  p.attractor = p.emitter;  // emitted exactly at the attractor
  p.turbulence = 1e300;
  p.turbulence_scale = 1e-300;
  p.obstacles = {{p.emitter, 2.0}, {{0, 0, 0}, 1e300}};
  expect_finite_run(p, "all extreme");
}

}  // namespace
}  // namespace cglab::particles
