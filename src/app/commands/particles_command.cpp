// `cglab particles run [--config FILE] [--set KEY=VALUE …] [--seed N] [--steps N]
// [--state-in CSV] [--state-out CSV] [--threads N]` (docs/reference.md, "Particles"): runs the
// simulation headlessly and writes the final state CSV (to --state-out, atomically, or stdout).
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "app/args.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/progress.h"
#include "core/standard_output.h"
#include "core/text_input.h"
#include "core/thread_pool.h"
#include "curves/bezier_curve.h"
#include "curves/curve_file.h"
#include "curves/curve_walker.h"
#include "particles/curve_animation.h"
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
                   "particles run [--config FILE] [--set KEY=VALUE ...] [--seed N] [--steps N] [--state-in CSV] "
                   "[--state-out CSV] [--curve FILE]",
                   "Run the particle system for N steps (contract order: forces, Euler, obstacles, lifetimes and\n"
                   "re-emission) and write the state CSV id,px,py,pz,vx,vy,vz,mass,life (%.17g).\n" +
                       keys_help());
  parser.positional("ACTION", "run")
      .option("--config", "FILE", "config file of KEY VALUE... and obstacle CX CY CZ R lines (- for standard input)")
      .option("--set", "KEY=VALUE", "set one key after --config", true)
      .option("--seed", "N", "seed of the emission generator (default 1)")
      .option("--steps", "N", "steps to run (default 1)")
      .option("--state-in", "CSV", "simulate exactly these particles (count is ignored)")
      .option("--state-out", "CSV", "write the final state here (atomically; folder checked first) instead of stdout")
      .option("--threads", "N", "worker threads (default 1; 0 = all cores; the result does not depend on it)")
      .option("--curve", "FILE",
              "animate emitter, attractor and k1 along this Bezier curve file, as the lab does: before each step the "
              "curve advances one t-increment and its sample sets them (k1 scaled by the curve)")
      .option("--curve-increment", "T",
              "with --curve: t-increment per step along each segment (the lab's curve.increment, default 0.004)")
      .option("--curve-method", "direct|forward",
              "with --curve: evaluation by the matrix form or forward differences (default forward, as the lab)");
  if (!parser.parse(args)) return 0;
  if (*parser.positional_value("ACTION") != "run")
    parser.fail("unknown action '" + *parser.positional_value("ACTION") + "' (expected: run)");

  std::optional<OutputFiles> state_out;  // checked now, before any simulation
  if (parser.has("--state-out")) state_out.emplace().add(parser.get("--state-out"));

  particles::ParticleParameters parameters;
  particles::SettingOrigins origins;
  if (parser.has("--config"))
    particles::read_config(parser.get("--config"), parameters, &origins, InputFile::Stdin::allowed);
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
  if (!seed) parser.fail("--seed: expected a non-negative integer, found " + quote_token(seed_text));
  const int steps = parser.get_int("--steps", 1, 0, 1000000000);
  const int threads = parser.get_int("--threads", 1, 0, 1024);

  particles::ParticleState initial;
  if (parser.has("--state-in")) {
    initial = particles::read_state_csv(parser.get("--state-in"));
    parameters.count = 0;  // exactly the file's particles are simulated
  }
  // The lab's Bezier animation (Assignment 5 Part II): the curve's current sample sets the emitter,
  // the attractor and (scaling the user's k1) k1 before the first emission and before every step.
  std::optional<curves::BezierCurve> curve;
  std::optional<curves::CurveWalker> walker;
  double k1_reference = 1;
  const double user_k1 = parameters.k1;
  if (parser.has("--curve")) {
    const std::string path = parser.get("--curve");
    auto sets = curves::read_curve_file(path);
    if (sets.front().size() < 3)
      throw Error(path + ": a curve for the particles needs at least 3 values a line (the emitter x y z)");
    curve.emplace(std::move(sets));
    const double increment = parser.get_double("--curve-increment", particles::kDefaultCurveIncrement);
    if (!(increment > 0 && increment <= 1)) parser.fail("--curve-increment expects a number in (0, 1]");
    const std::string method = parser.get("--curve-method", "forward");
    if (method != "direct" && method != "forward")
      parser.fail("--curve-method expects direct or forward, found " + quote_token(method));
    walker.emplace(*curve, curves::steps_for_increment(increment),
                   method == "direct" ? curves::Method::Direct : curves::Method::Forward);
    k1_reference = particles::k1_curve_reference(curve->points());
    particles::apply_curve_sample(walker->value(), k1_reference, user_k1, parameters);
  } else if (parser.has("--curve-increment") || parser.has("--curve-method")) {
    parser.fail("--curve-increment and --curve-method need --curve");
  }
  const std::uint64_t particle_count =
      parser.has("--state-in") ? initial.size() : static_cast<std::uint64_t>(parameters.count);
  check_memory(memory_product(particle_count, particles::kParticleBytes + particles::kParticleCsvBytes),
               "a run of " + std::to_string(particle_count) + " particles");
  particles::ParticleSystem system(parameters, static_cast<std::uint64_t>(*seed), threads, &shared_thread_pool());
  if (parser.has("--state-in")) system.set_state(std::move(initial));
  Progress progress("particles run", "steps", static_cast<std::uint64_t>(steps));
  for (int i = 0; i < steps; ++i) {
    progress.update(static_cast<std::uint64_t>(i));
    if (walker) {
      walker->advance();
      particles::apply_curve_sample(walker->value(), k1_reference, user_k1, system.parameters());
    }
    system.step();
  }

  const std::string csv = particles::format_state_csv(system.state());
  if (state_out) {
    state_out->stage(0, csv);
    state_out->commit();
    return 0;
  }
  write_standard_output(csv);
  return 0;
}

}  // namespace cglab
