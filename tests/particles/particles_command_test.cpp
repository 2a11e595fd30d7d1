// `cglab particles run` through the real binary (docs/reference.md, "Particles"): one step of a state
// file against the independent reference, --set after --config, ids kept and count ignored with
// --state-in, seeds reproducible byte for byte, and FILE:LINE refusals of bad inputs.
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "particles/particle_step_reference.h"
#include "particles/state_csv.h"
#include "support/run_command.h"

namespace cglab::particles {
namespace {

using cglab::testing::run_cglab;
using cglab::testing::write_whole_file;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "particles_cli_" + std::to_string(::getpid()) + "_" + name;
}

TEST(ParticlesCommand, OneStepOfAStateFileMatchesTheReference) {
  ParticleParameters q;
  q.dt = 0.05, q.restitution = 0.25, q.k1 = 2, q.k2 = 0.4, q.wind = {1, 0, -0.5}, q.attractor = {0.5, 3, 0};
  q.near = 0.01, q.far = 100;
  q.obstacles = {{{0, 0, 0}, 1.5}, {{1, 0, 0}, 0.8}};
  const std::string config = temp("step.cfg"), in = temp("step_in.csv"), out = temp("step_out.csv");
  write_whole_file(config,
                   "# a test scene\ndt 0.1\nrestitution 0.25\nk1 2\nk2 0.4\nwind 1 0 -0.5\nattractor 0.5 3 0\n"
                   "near 0.01\nfar 100\nobstacle 0 0 0 1.5\nobstacle 1 0 0 0.8\n");
  Rng rng(5);
  std::vector<ReferenceParticle> ps;
  std::string csv = std::string(kStateCsvHeader) + "\n";
  for (int i = 0; i < 50; ++i) {
    ps.push_back({{rng.uniform(-1, 2), rng.uniform(-1, 1), rng.uniform(-1, 1)},
                  {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)},
                  rng.uniform(0.5, 3),
                  40 + i});
    char line[400];
    std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", 1000 - i, ps.back().p.x,
                  ps.back().p.y, ps.back().p.z, ps.back().v.x, ps.back().v.y, ps.back().v.z, ps.back().mass,
                  ps.back().life);
    csv += line;
  }
  write_whole_file(in, csv);
  const auto r =
      run_cglab("particles run --config '" + config + "' --set dt=0.05 --set count=3 --steps 1 --state-in '" + in +
                    "' --state-out '" + out + "'",
                out);
  ASSERT_EQ(r.status, 0) << r.err;
  const ParticleState s = read_state_csv(out);
  ASSERT_EQ(s.size(), ps.size());  // count ignored
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto e = reference_step(q, ps[i]);
    EXPECT_EQ(s.id[i], static_cast<std::int64_t>(1000 - i));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.position(i)[k], e.p[k], 1e-12 * std::max(1.0, std::abs(e.p[k])));
      EXPECT_NEAR(s.velocity(i)[k], e.v[k], 1e-12 * std::max(1.0, std::abs(e.v[k])));
    }
    EXPECT_EQ(s.mass[i], e.mass);
    EXPECT_EQ(s.life[i], e.life);
  }
}

TEST(ParticlesCommand, SeedsAreReproducibleByteForByte) {
  const std::string scratch = temp("seed");
  const std::string args = "particles run --set count=2000 --set life_min=3 --set life_max=20 --steps 40";
  const auto a = run_cglab(args + " --seed 12", scratch), b = run_cglab(args + " --seed 12 --threads 2", scratch);
  const auto c = run_cglab(args + " --seed 13", scratch);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 2001);
}

// `--steps 0` shows the initial state spread around the emitter (default start_radius 1),
// reproducibly for a seed; `--set start_radius=0` puts every particle on the emitter.
TEST(ParticlesCommand, InitialStateIsSpreadAroundTheEmitterReproducibly) {
  const std::string scratch = temp("start"), csv = temp("start.csv");
  const std::string args = "particles run --set count=500 --set emitter=1,2,3 --steps 0 --seed 4";
  const auto a = run_cglab(args, scratch), b = run_cglab(args, scratch),
             zero = run_cglab(args + " --set start_radius=0", scratch);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(zero.status, 0) << zero.err;
  EXPECT_EQ(a.out, b.out);
  write_whole_file(csv, a.out);
  const ParticleState spread = read_state_csv(csv);
  write_whole_file(csv, zero.out);
  const ParticleState at_emitter = read_state_csv(csv);
  ASSERT_EQ(spread.size(), 500u);
  ASSERT_EQ(at_emitter.size(), 500u);
  double farthest = 0;
  for (std::size_t i = 0; i < spread.size(); ++i) {
    farthest = std::max(farthest, length(spread.position(i) - Vec3d(1, 2, 3)));
    EXPECT_EQ(at_emitter.position(i), Vec3d(1, 2, 3));
  }
  EXPECT_LE(farthest, 1.0);
  EXPECT_GT(farthest, 0.9);  // of 500 uniform points in the unit ball, P(all within 0.9) = 0.729^500
}

TEST(ParticlesCommand, RefusesBadFilesWithFileAndLine) {
  const std::string state = temp("bad.csv"), config = temp("bad.cfg"), scratch = temp("bad");
  write_whole_file(state, std::string(kStateCsvHeader) + "\n0,0,0,0,0,0,0,1,5\n1,0,0,0,0,0,0,0,5\n");
  auto r = run_cglab("particles run --state-in '" + state + "'", scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(state + ":3: mass must be > 0"), std::string::npos) << r.err;
  write_whole_file(config, "dt 0.1\n# comment\nwind 1 2 x\n");
  r = run_cglab("particles run --config '" + config + "'", scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(config + ":3: wind: expected a finite number, found 'x'"), std::string::npos) << r.err;
  EXPECT_NE(run_cglab("particles run --set dt=abc", scratch).status, 0);
  EXPECT_NE(run_cglab("particles run --set life_min=50 --set life_max=10", scratch).status, 0);
  EXPECT_NE(run_cglab("particles run --state-in /nonexistent.csv", scratch).status, 0);
  EXPECT_NE(run_cglab("particles run --steps -1", scratch).status, 0);
  EXPECT_NE(run_cglab("particles walk", scratch).status, 0);
}

}  // namespace
}  // namespace cglab::particles
