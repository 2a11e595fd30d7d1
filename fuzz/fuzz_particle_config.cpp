// Fuzz target for particle configs (particles/particle_config.h): a config file read over the
// defaults, or — for an input starting with '@' — `--set KEY=VALUE` assignments, one a line. What
// is accepted must be finite where the contract says so, and format_config must write it back as
// a config that reads to the same parameters.
#include <cmath>

#include "fuzz_support.h"
#include "particles/particle_config.h"

using namespace cglab;
using namespace cglab::particles;

namespace {

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check(const ParticleParameters& p) {
  fuzz::require(
      std::isfinite(p.dt) && p.dt >= 0 && std::isfinite(p.k1) && std::isfinite(p.k2) && std::isfinite(p.restitution),
      "non-finite or negative constant accepted");
  fuzz::require(finite(p.wind) && finite(p.attractor) && finite(p.emitter) && finite(p.velocity),
                "non-finite vector accepted");
  fuzz::require(std::isfinite(p.near) && std::isfinite(p.far) && std::isfinite(p.mass) && p.mass > 0,
                "bad distance or mass accepted");
  fuzz::require(p.count >= 0 && p.life_min >= 1 && p.life_max >= 1, "bad count or life accepted");
  for (const Obstacle& o : p.obstacles)
    fuzz::require(finite(o.center) && std::isfinite(o.radius) && o.radius > 0,
                  "obstacle with a radius <= 0 or non-finite values");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  ParticleParameters parameters;
  if (!text.empty() && text[0] == '@') {
    std::size_t start = 1;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      try {
        apply_assignment(parameters, text.substr(start, end - start));
      } catch (const InputError& e) {
        fuzz::violated(std::string("--set gave an InputError: ") + e.what());
      } catch (const Error&) {
        // Refused: the parameters must be as before (checked below, like accepted ones).
      }
      check(parameters);
      start = end + 1;
    }
  } else if (!fuzz::expect_success_or_refusal(
                 text, "fuzz.config", [&] { parse_config_text("fuzz.config", std::string(text), parameters); })) {
    return 0;  // refused: the command exits, the half-read parameters are never used
  }
  check(parameters);
  try {
    validate(parameters);
  } catch (const InputError& e) {
    fuzz::violated(std::string("validate gave an InputError: ") + e.what());
  } catch (const Error&) {
    return 0;
  }
  const std::string formatted = format_config(parameters);
  ParticleParameters again;
  try {
    parse_config_text("formatted.config", formatted, again);
  } catch (const Error& e) {
    fuzz::violated(std::string("format_config wrote what parse_config_text refuses: ") + e.what() + "\n" + formatted);
  }
  fuzz::require(format_config(again) == formatted, "format_config does not round-trip:\n" + formatted);
  return 0;
}
