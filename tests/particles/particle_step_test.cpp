// The step against an independent computation (contract order), collision response on both sides
// of the inward test, push-out, lifetimes and the re-emission conditions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/rng.h"
#include "fast_step_cases.h"
#include "particles/particle_step.h"
#include "particles/particle_step_reference.h"
#include "particles/particle_system.h"
#include "particles/wind_field.h"

namespace cglab::particles {
namespace {

void expect_near_relative(const Vec3d& a, const Vec3d& b, double tolerance, const std::string& what) {
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(a[k], b[k], tolerance * std::max(1.0, std::abs(b[k]))) << what << " component " << k;
}

ParticleParameters scene() {
  ParticleParameters q;
  q.dt = 0.02, q.restitution = 0.7, q.k1 = 3.5, q.k2 = 0.8;
  q.wind = {0.3, -0.2, 0.5};
  q.attractor = {1.0, 2.0, -1.0};
  q.near = 0.01, q.far = 1e3;
  // Two overlapping spheres: a particle inside both is bounced by the first, then (on the result)
  // tested against the second.
  q.obstacles = {{{0, 0, 0}, 1.0}, {{0.5, 0, 0}, 1.0}};
  return q;
}

TEST(ParticlesStep, MatchesAnIndependentComputationInContractOrder) {
  const ParticleParameters q = scene();
  Rng rng(42);
  std::vector<ReferenceParticle> ps;
  for (int i = 0; i < 600; ++i)  // more than one block of the loop, with a ragged tail
    ps.push_back({{rng.uniform(-1.5, 2), rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)},
                  {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)},
                  rng.uniform(0.5, 2.0),
                  static_cast<int>(rng.integer(50, 60))});
  ParticleState s = state_of(ps);
  int bounced = 0;
  for (int step = 0; step < 5; ++step) {
    std::vector<std::uint32_t> emit;
    step_range(q, s, 0, s.size(), emit);
    EXPECT_TRUE(emit.empty());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const ReferenceParticle before = ps[i];
      ps[i] = reference_step(q, ps[i]);
      const Vec3d free_v =
          before.v + q.dt * ((q.k1 * normalize(q.attractor - before.p) / length_squared(q.attractor - before.p)) -
                             (q.k2 / before.mass) * (before.v - q.wind));
      if (!(ps[i].v == free_v)) ++bounced;
      expect_near_relative(s.position(i), ps[i].p, 1e-12, "position");
      expect_near_relative(s.velocity(i), ps[i].v, 1e-12, "velocity");
      EXPECT_EQ(s.life[i], ps[i].life);
      EXPECT_EQ(s.mass[i], ps[i].mass);
    }
  }
  EXPECT_GT(bounced, 50);  // the obstacles were exercised, not just the free flight
}

// step_range (on x86-64 with AVX-512: one fused pass, eight particles at a time) against
// step_range_passes (the blocked passes every CPU runs), bit for bit: positions, velocities, lives
// and the re-emission list, in both collision modes, for ranges that start and end anywhere (the
// fused pass's last particles fall back to the passes), with particles inside two overlapping
// spheres, at the attractor, and with states that overflow to inf and NaN. Where the CPU has no
// AVX-512 the two are the same code and this holds trivially.
TEST(ParticlesStep, TheFusedNativeStepGivesTheSameBitsAsThePasses) {
  expect_fast_form_equals_passes(step_range, step_range_passes);
}

TEST(ParticlesStep, TurbulentWindFieldIsDivergenceFreeAndDrivesTheDrag) {
  // Central differences of the ABC flow: ∂u/∂x + ∂v/∂y + ∂w/∂z = 0 everywhere.
  Rng rng(8);
  for (int i = 0; i < 50; ++i) {
    const double x = rng.uniform(-9, 9), y = rng.uniform(-9, 9), z = rng.uniform(-9, 9), h = 1e-5;
    const double div = (abc_flow(x + h, y, z).x - abc_flow(x - h, y, z).x + abc_flow(x, y + h, z).y -
                        abc_flow(x, y - h, z).y + abc_flow(x, y, z + h).z - abc_flow(x, y, z - h).z) /
                       (2 * h);
    EXPECT_NEAR(div, 0.0, 1e-8);
  }
  ParticleParameters q = scene();
  q.turbulence = 2.5, q.turbulence_scale = 0.6;
  std::vector<ReferenceParticle> ps = {{{0.3, 1.4, -0.2}, {1, 0, 0}, 1.5, 9}, {{-1.2, 0.1, 0.9}, {0, -1, 2}, 0.7, 9}};
  ParticleState s = state_of(ps);
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, s.size(), emit);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const ReferenceParticle e = reference_step(q, ps[i]);
    expect_near_relative(s.position(i), e.p, 1e-12, "position");
    expect_near_relative(s.velocity(i), e.v, 1e-12, "velocity");
    ParticleParameters calm = q;
    calm.turbulence = 0;
    EXPECT_GT(length(reference_step(calm, ps[i]).v - e.v), 1e-3);  // the field really acts
  }
}

// With dt = 0 and no forces the Euler step leaves p and v alone, isolating the collision response.
ParticleParameters collision_only(double restitution) {
  ParticleParameters q;
  q.dt = 0, q.k1 = 0, q.k2 = 0, q.restitution = restitution, q.near = 0, q.far = 1e9;
  q.obstacles = {{{0, 0, 0}, 2.0}};
  return q;
}

TEST(ParticlesCollision, InwardVelocityInsideIsBouncedAsVtMinusCVn) {
  const ParticleParameters q = collision_only(0.5);
  // At (1, 0, 0) inside the sphere: n = +x; v = (-2, 3, 1) moves inward.
  ParticleState s = state_of({{{1, 0, 0}, {-2, 3, 1}, 1, 10}});
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, 1, emit);
  EXPECT_EQ(s.velocity(0), Vec3d(1, 3, 1));  // v_t = (0,3,1), v_n = (-2,0,0): v_t - 0.5 v_n
  EXPECT_EQ(s.position(0), Vec3d(1, 0, 0));  // p unchanged without push-out
}

TEST(ParticlesCollision, OutwardVelocityInsideAndInwardOutsideAreLeftAlone) {
  const ParticleParameters q = collision_only(0.5);
  ParticleState s = state_of({{{1, 0, 0}, {2, 3, 1}, 1, 10},      // inside, moving out: no sticking
                              {{0, 1.5, 0}, {0.5, 0, 0}, 1, 10},  // inside, tangential (v·n = 0)
                              {{3, 0, 0}, {-2, 0, 0}, 1, 10}});   // outside, moving in
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, 3, emit);
  EXPECT_EQ(s.velocity(0), Vec3d(2, 3, 1));
  EXPECT_EQ(s.velocity(1), Vec3d(0.5, 0, 0));
  EXPECT_EQ(s.velocity(2), Vec3d(-2, 0, 0));
}

TEST(ParticlesCollision, ZeroRestitutionStopsTheNormalMotionAndNeverSticks) {
  ParticleParameters q = collision_only(0.0);
  q.dt = 0.1;
  // Falling into the sphere: the first step lands inside and keeps only v_t; from there the
  // particle slides outward (v·n > 0 at every later position), so it is never bounced again.
  ParticleState s = state_of({{{2.05, 0, 0}, {-1, 1, 0}, 1, 100}});
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, 1, emit);
  const Vec3d p1 = s.position(0), v1 = s.velocity(0);
  ASSERT_LT(length(p1), 2.0);
  EXPECT_NEAR(dot(v1, normalize(p1)), 0.0, 1e-15);
  EXPECT_NEAR(length(v1), std::abs(cross(Vec3d(-1, 1, 0), normalize(p1)).z), 1e-15);
  for (int i = 0; i < 3; ++i) step_range(q, s, 0, 1, emit);
  EXPECT_EQ(s.velocity(0), v1);
}

TEST(ParticlesCollision, PushOutMovesTheParticleToTheSurface) {
  ParticleParameters q = collision_only(1.0);
  q.push_out = true;
  ParticleState s = state_of({{{0, -1, 0}, {0, 2, 0}, 1, 10}, {{0, -1, 0}, {0, -2, 0}, 1, 10}});
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, 2, emit);
  EXPECT_EQ(s.velocity(0), Vec3d(0, -2, 0));  // bounced (c = 1)
  EXPECT_NEAR(s.position(0).y, -2.0, 1e-15);  // and moved out along n
  EXPECT_EQ(s.position(1), Vec3d(0, -1, 0));  // moving out: left inside, untouched
}

TEST(ParticlesLifetime, DecrementsOncePerStepAndListsLifeZeroFarAndNear) {
  ParticleParameters q = collision_only(0.5);
  q.obstacles.clear();
  q.attractor = {5, 0, 0};
  q.near = 0.5, q.far = 10;
  ParticleState s = state_of({{{0, 0, 0}, {0, 0, 0}, 1, 3},
                              {{0, 0, 0}, {0, 0, 0}, 1, 1},      // life reaches 0
                              {{10.5, 0, 0}, {0, 0, 0}, 1, 9},   // farther than far
                              {{5.2, 0.1, 0}, {0, 0, 0}, 1, 9},  // closer than near
                              {{9.9, 0, 0}, {0, 0, 0}, 1, 9}});  // inside far, outside near
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, s.size(), emit);
  EXPECT_EQ(emit, (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(s.life[0], 2);
  EXPECT_EQ(s.life[4], 8);
}

TEST(ParticlesLifetime, ReEmittedParticlesStartAtTheEmitterWithRandomisedVelocityMassAndLife) {
  ParticleParameters q;
  q.count = 2000;
  q.life_min = 5, q.life_max = 9;
  q.emitter = {0.25, -1, 3};
  q.velocity = {1, 2, 3}, q.velocity_spread = 0.5, q.mass = 2, q.mass_spread = 0.25;
  ParticleSystem system(q, 9);
  std::size_t emitted = 0;
  for (int step = 0; step < 12; ++step) {
    std::vector<std::int32_t> life_before(system.state().life);
    system.step();
    const ParticleState& s = system.state();
    for (const std::uint32_t i : system.last_emitted()) {
      ++emitted;
      EXPECT_EQ(s.position(i), q.emitter);
      EXPECT_LE(length(s.velocity(i) - q.velocity), 0.5);
      EXPECT_GE(s.mass[i], 1.5);
      EXPECT_LT(s.mass[i], 2.5);
      EXPECT_GE(s.life[i], 5);
      EXPECT_LE(s.life[i], 9);
      EXPECT_EQ(s.id[i], static_cast<std::int64_t>(i));
    }
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.life[i] != life_before[i] - 1) {
        EXPECT_TRUE(std::binary_search(system.last_emitted().begin(), system.last_emitted().end(),
                                       static_cast<std::uint32_t>(i)));
      }
  }
  // Every initial life is at most 9, so every particle has been re-emitted at least once.
  EXPECT_GE(emitted, 2000u);
}

// The reference step (src/particles/particle_step_reference.h) in every mode against the fast one:
// push-out on, the particle at the attractor, and the re-emission decision — on 4000 particles,
// a quarter of them due for re-emission by life, distance from the origin or from the attractor.
TEST(ParticleStepReference, EqualsTheFastStepWithPushOutAndReemission) {
  ParticleParameters q = scene();
  q.push_out = true, q.near = 0.3, q.far = 2.5;
  Rng rng(515);
  std::vector<ReferenceParticle> ps;
  for (int i = 0; i < 4000; ++i)
    ps.push_back({{rng.uniform(-2, 2.5), rng.uniform(-1.5, 2.5), rng.uniform(-1.5, 1.5)},
                  {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)},
                  rng.uniform(0.5, 2.0),
                  static_cast<int>(rng.integer(1, 4))});
  ps[7].p = q.attractor;  // no direction to the attractor: no attractor force
  ParticleState s = state_of(ps);
  std::vector<std::uint32_t> emit;
  step_range(q, s, 0, s.size(), emit);
  std::vector<std::uint32_t> expected_emit;
  int pushed = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const ReferenceParticle e = reference_step(q, ps[i]);
    ASSERT_TRUE(std::isfinite(e.v.x)) << i;
    if (!(e.p == ps[i].p + q.dt * ps[i].v)) ++pushed;
    expect_near_relative(s.position(i), e.p, 1e-12, "position " + std::to_string(i));
    expect_near_relative(s.velocity(i), e.v, 1e-12, "velocity " + std::to_string(i));
    EXPECT_EQ(s.life[i], e.life);
    if (due_for_reemission(q, e)) expected_emit.push_back(static_cast<std::uint32_t>(i));
  }
  EXPECT_EQ(emit, expected_emit);
  EXPECT_GT(pushed, 200);
  EXPECT_GT(expected_emit.size(), 1000u);
  EXPECT_LT(expected_emit.size(), 3500u);
}

}  // namespace
}  // namespace cglab::particles
