// The browser build's two-lane particle update (particle_step.cpp's WebAssembly SIMD section,
// compiled here natively as step_range_passes_by_two) against the library's step_range_passes
// (the form the page runs; step_range may take its AVX-512 path instead): the same bits in every
// array and the same particles listed for re-emission.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "particles/particle_step.h"

namespace cglab::particles {

void step_range_passes_by_two(const ParticleParameters& parameters, ParticleState& state, std::size_t begin,
                              std::size_t end, std::vector<std::uint32_t>& to_emit);

namespace {

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b, const char* what, int step) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << what << "[" << i << "] after step " << step << ": " << a[i] << " vs " << b[i];
}

TEST(ParticleStepByTwo, SameBitsAsTheLibrarysPasses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3), mass(0.5, 1.5);
  ParticleParameters q;
  q.dt = 0.02, q.restitution = 0.7, q.k1 = 3.5, q.k2 = 0.8;
  q.wind = {0.3, -0.2, 0.5};
  q.attractor = {1.0, 2.0, -1.0};
  q.near = 0.05, q.far = 6;
  q.obstacles = {{{0, 0, 0}, 1.2}, {{2, -1, 1}, 0.8}, {{-2, 1, 0}, 1.0}, {{0, 2, 2}, 0.5}};
  for (const bool push_out : {false, true}) {
    q.push_out = push_out;
    // An odd count over several 256-particle blocks: the pairs, a block's odd tail and the last one.
    constexpr std::size_t kCount = 1001;
    ParticleState s;
    s.resize(kCount);
    for (std::size_t i = 0; i < kCount; ++i) {
      s.id[i] = static_cast<std::int64_t>(i);
      s.set_position(i, {u(rng), u(rng), u(rng)});
      s.set_velocity(i, {u(rng), u(rng), u(rng)});
      s.mass[i] = mass(rng);
      s.life[i] = static_cast<std::int32_t>(rng() % 40);
    }
    s.set_position(7, q.attractor);  // r = 0: no attractor force
    ParticleState t = s;
    std::size_t emitted = 0;
    for (int step = 0; step < 30; ++step) {
      std::vector<std::uint32_t> emit_s, emit_t;
      step_range_passes(q, s, 0, 500, emit_s);  // two ranges, as two threads would split it
      step_range_passes(q, s, 500, kCount, emit_s);
      step_range_passes_by_two(q, t, 0, 500, emit_t);
      step_range_passes_by_two(q, t, 500, kCount, emit_t);
      ASSERT_EQ(emit_s, emit_t) << "step " << step;
      expect_same_bits(s.px, t.px, "px", step), expect_same_bits(s.py, t.py, "py", step);
      expect_same_bits(s.pz, t.pz, "pz", step), expect_same_bits(s.vx, t.vx, "vx", step);
      expect_same_bits(s.vy, t.vy, "vy", step), expect_same_bits(s.vz, t.vz, "vz", step);
      ASSERT_EQ(s.life, t.life);
      emitted += emit_s.size();
    }
    EXPECT_GT(emitted, 500u);  // particles do die, leave and reach the attractor
  }
}

}  // namespace
}  // namespace cglab::particles
