// Fuzz target for particle emission and stepping (`velocity=1e308` once wrote inf
// into a state CSV that cglab then refused): a config that parse_config_text and validate accept is
// simulated — up to 64 particles, a few steps — and the state it reaches must be one cglab itself
// reads back: format_state_csv then parse_state_csv (finite numbers, mass > 0, life >= 1,
// distinct ids), unchanged by the round trip.
#include <algorithm>

#include "fuzz_support.h"
#include "particles/particle_config.h"
#include "particles/particle_system.h"
#include "particles/state_csv.h"

using namespace cglab;
using namespace cglab::particles;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int steps = data[0] % 8;  // the first byte picks --steps
  const std::string_view text = fuzz::as_text(data + 1, size - 1);
  ParticleParameters parameters;
  if (!fuzz::expect_success_or_refusal(text, "fuzz.config",
                                       [&] { parse_config_text("fuzz.config", std::string(text), parameters); }))
    return 0;
  try {
    validate(parameters);
  } catch (const Error&) {
    return 0;  // refused before any particle exists
  }
  parameters.count = std::min(parameters.count, 64LL);
  ParticleSystem system(parameters, 1 + data[0]);
  for (int step = 0; step <= steps; ++step) {
    if (step > 0) system.step();
    const std::string csv = format_state_csv(system.state());
    ParticleState back;
    try {
      back = parse_state_csv("state.csv", csv);
    } catch (const Error& e) {
      fuzz::violated(std::string("a simulated state that cglab refuses to read: ") + e.what());
    }
    fuzz::require(format_state_csv(back) == csv, "the state CSV does not round-trip");
  }
  return 0;
}
