// Fuzz target for the particle state CSV (particles/state_csv.h): a state is accepted only with
// finite values, mass > 0, life >= 1 and distinct ids, and format_state_csv writes it back as a
// CSV that reads to the same state.
#include <cmath>
#include <set>

#include "fuzz_support.h"
#include "particles/state_csv.h"

using namespace cglab;
using namespace cglab::particles;

namespace {

bool same(const ParticleState& a, const ParticleState& b) {
  return a.id == b.id && a.px == b.px && a.py == b.py && a.pz == b.pz && a.vx == b.vx && a.vy == b.vy && a.vz == b.vz &&
         a.mass == b.mass && a.life == b.life;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  fuzz::expect_success_or_refusal(text, "fuzz.csv", [&] {
    const ParticleState state = parse_state_csv("fuzz.csv", std::string(text));
    const std::size_t n = state.size();
    fuzz::require(state.id.size() == n && state.py.size() == n && state.pz.size() == n && state.vx.size() == n &&
                      state.vy.size() == n && state.vz.size() == n && state.mass.size() == n && state.life.size() == n,
                  "state arrays of different lengths");
    std::set<std::int64_t> ids;
    for (std::size_t i = 0; i < n; ++i) {
      for (double v : {state.px[i], state.py[i], state.pz[i], state.vx[i], state.vy[i], state.vz[i], state.mass[i]})
        fuzz::require(std::isfinite(v), "non-finite value accepted");
      fuzz::require(state.mass[i] > 0 && state.life[i] >= 1, "mass <= 0 or life < 1 accepted");
      fuzz::require(ids.insert(state.id[i]).second, "repeated id accepted");
    }
    const std::string formatted = format_state_csv(state);
    ParticleState again;
    try {
      again = parse_state_csv("formatted.csv", formatted);
    } catch (const Error& e) {
      fuzz::violated(std::string("format_state_csv wrote what parse_state_csv refuses: ") + e.what());
    }
    fuzz::require(same(again, state), "format_state_csv does not round-trip");
  });
  return 0;
}
