// `cglab particles run [--config FILE] [--set KEY=VALUE …] [--seed N] [--steps N]
// [--state-in CSV] [--state-out CSV] [--threads N]` (CONTRACTS.md "Particles"): runs the
// simulation headlessly and writes the final state CSV (to --state-out, atomically, or stdout).
#include <cstdio>
#include <limits>
#include <string>

#include "app/args.h"
#include "core/atomic_file.h"
#include "core/text_input.h"
#include "particles/particle_config.h"
#include "particles/particle_system.h"
#include "particles/state_csv.h"

namespace cglab {

namespace {

std::string keys_help() {
  std::string out = "Keys (config lines 'KEY VALUE...', or --set KEY=VALUE with vectors as X,Y,Z):\n";
  for (const auto& k : particles::setting_keys()) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-16s %-11s %s\n", k.key, k.value, k.help);
    out += line;
  }
  out += "  obstacle         CX CY CZ R  a sphere (config only); a config's obstacles replace the 4 defaults";
  return out;
}

}  // namespace

int run_particles_command(std::span<const std::string> args) {
  ArgParser parser("particles",
                   "particles run [--config FILE] [--set KEY=VALUE ...] [--seed N] [--steps N] [--state-in CSV] [--state-out CSV]",
                   "Run the particle system for N steps (contract order: forces, Euler, obstacles, lifetimes and\n"
                   "re-emission) and write the state CSV id,px,py,pz,vx,vy,vz,mass,life (%.17g).\n" + keys_help());
  parser.positional("ACTION", "run")
      .option("--config", "FILE", "config file of KEY VALUE... and obstacle CX CY CZ R lines (- for standard input)")
      .option("--set", "KEY=VALUE", "set one key after --config", true)
      .option("--seed", "N", "seed of the emission generator (default 1)")
      .option("--steps", "N", "steps to run (default 1)")
      .option("--state-in", "CSV", "simulate exactly these particles (count is ignored)")
      .option("--state-out", "CSV", "write the final state here (atomically) instead of stdout")
      .option("--threads", "N", "worker threads (default 1; 0 = all cores; the result does not depend on it)");
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("ACTION") != "run") parser.fail("unknown action '" + *parser.positional_value("ACTION") + "' (expected: run)");

  particles::ParticleParameters parameters;
  particles::SettingOrigins origins;
  if (parser.has("--config")) particles::read_config(parser.get("--config"), parameters, &origins, InputFile::Stdin::allowed);
  for (const auto& assignment : parser.all("--set")) {
    try {
      particles::apply_assignment(parameters, assignment, &origins);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      parser.fail(e.what());  // wrong usage: exit 2 (the message already names the assignment)
    }
  }
  particles::validate(parameters, &origins);
  const std::string seed_text = parser.get("--seed", "1");
  const auto seed = parse_integer(seed_text, 0, std::numeric_limits<long long>::max());
  if (!seed) parser.fail("--seed: expected a non-negative integer, found '" + seed_text + "'");
  const int steps = parser.get_int("--steps", 1, 0, 1000000000);
  const int threads = parser.get_int("--threads", 1, 0, 1024);

  particles::ParticleState initial;
  if (parser.has("--state-in")) {
    initial = particles::read_state_csv(parser.get("--state-in"));
    parameters.count = 0;  // exactly the file's particles are simulated
  }
  particles::ParticleSystem system(parameters, static_cast<std::uint64_t>(*seed), threads);
  if (parser.has("--state-in")) system.set_state(std::move(initial));
  for (int i = 0; i < steps; ++i) system.step();

  const std::string csv = particles::format_state_csv(system.state());
  if (parser.has("--state-out")) {
    write_file_atomically(parser.get("--state-out"), csv);
    return 0;
  }
  std::fwrite(csv.data(), 1, csv.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace cglab
