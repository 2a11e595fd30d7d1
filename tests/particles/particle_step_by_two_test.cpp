// The browser build's fused two-lane particle step (particle_step.cpp's WebAssembly SIMD section,
// compiled here natively as step_range_by_two) against the library's step_range_passes: the same
// bits in every array and the same particles listed for re-emission, on the hard cases.
#include <gtest/gtest.h>

#include "fast_step_cases.h"
#include "particles/particle_step.h"

namespace cglab::particles {

void step_range_by_two(const ParticleParameters& parameters, ParticleState& state, std::size_t begin, std::size_t end,
                       std::vector<std::uint32_t>& to_emit);

namespace {

TEST(ParticleStepByTwo, TheFusedTwoLaneStepGivesTheSameBitsAsTheLibrarysPasses) {
  expect_fast_form_equals_passes(step_range_by_two, step_range_passes);
}

}  // namespace
}  // namespace cglab::particles
