// The particles lab's GL-free model (src/labs/particles/model/), without any GL context: the
// teaching views' numbers against the contract's formulas written out here (the shown forces
// k1·m·d/r² and −k2(v − v_wind), a bounce's v_n = (v·n)n, v_t = v − v_n and v_t − c·v_n), the
// explained step against the step the simulation took, the trail, particle and obstacle picking
// along rays, the colour table against the colour ramp, and the lab's curve animation against
// `cglab particles run --curve`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/rng.h"
#include "core/thread_pool.h"
#include "labs/particles/model/particle_colors.h"
#include "labs/particles/model/particles_model.h"
#include "particles/state_csv.h"
#include "support/run_command.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

std::unique_ptr<ParticlesModel> model_with(const std::vector<std::string>& settings) {
  auto model = std::make_unique<ParticlesModel>(test_lab_context());
  for (const auto& s : settings) model->controls().set(s);
  return model;
}

void expect_near(const Vec3d& a, const Vec3d& b, double tolerance, const char* what) {
  EXPECT_NEAR(a.x, b.x, tolerance) << what;
  EXPECT_NEAR(a.y, b.y, tolerance) << what;
  EXPECT_NEAR(a.z, b.z, tolerance) << what;
}

// The lab's simulation and its per-particle drawing work run on the context's pool, grown to the
// lab's threads; a context that lends none runs the lab on the calling thread alone.
TEST(ParticlesModel, RunsOnTheContextsPool) {
  ThreadPool pool(1);
  ParticlesModel model(test_lab_context(&pool));
  model.controls().set("threads", "3");
  model.update(1.0 / 60);
  EXPECT_EQ(model.pool(), &pool);
  EXPECT_EQ(pool.size(), 3);
  ParticlesModel alone(test_lab_context());
  EXPECT_EQ(alone.pool(), nullptr);
}

TEST(ParticlesModel, ShownForcesAreTheContractsFormulas) {
  auto model = model_with({"count=300", "warmup=40", "wind=0.7,-0.2,0.4", "k2=0.8", "inspect.particle=17"});
  for (int frame = 0; frame < 5; ++frame) model->update(1.0 / 60);
  const auto e = model->explanation();
  ASSERT_TRUE(e.has_value());
  const auto& s = model->system().state();
  const auto& q = model->system().parameters();
  // The contract: f = k1·m·d/r² − k2·(v − v_wind), d the unit vector from p to the attractor.
  const double px = s.px[17], py = s.py[17], pz = s.pz[17], m = s.mass[17];
  const double dx = q.attractor.x - px, dy = q.attractor.y - py, dz = q.attractor.z - pz;
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double k = q.k1 * m / (r * r * r);  // k1·m/r² times d = (dx, dy, dz)/r
  expect_near(e->attraction, {k * dx, k * dy, k * dz}, 1e-12 * std::abs(k) * r, "attraction");
  expect_near(e->drag, {-q.k2 * (s.vx[17] - 0.7), -q.k2 * (s.vy[17] + 0.2), -q.k2 * (s.vz[17] - 0.4)}, 1e-12, "drag");
  expect_near(e->force, e->attraction + e->drag, 1e-12, "sum");
  EXPECT_NEAR(e->r, r, 1e-12);
  EXPECT_GT(length(e->attraction), 0.0);
}

// The step the inspector explains is the step the simulation then takes (the fast step, tested
// equal to the reference one): position and velocity after the next frame.
TEST(ParticlesModel, ExplainedStepIsTheStepTheSimulationTakes) {
  auto model = model_with({"count=500", "warmup=60", "curve.animate=false", "steps_per_frame=1"});
  model->update(1.0 / 60);
  int checked = 0;
  for (int index : {3, 77, 250, 401}) {
    model->controls().set("inspect.particle=" + std::to_string(index));
    const auto e = model->explanation();
    ASSERT_TRUE(e.has_value());
    const int life = model->system().state().life[static_cast<std::size_t>(index)];
    model->update(1.0 / 60);
    if (life <= 1) continue;  // re-emitted: another particle in the slot
    const auto& s = model->system().state();
    expect_near(s.position(static_cast<std::size_t>(index)), e->after.p, 1e-12, "position");
    expect_near(s.velocity(static_cast<std::size_t>(index)), e->after.v, 1e-12, "velocity");
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(ParticlesModel, BounceSplitsTheVelocityAsTheSpecWrites) {
  auto model = model_with({"count=4000", "warmup=100", "curve.animate=false", "steps_per_frame=1", "restitution=0.45"});
  model->update(1.0 / 60);
  model->controls().invoke("inspect.pick");  // the first particle about to bounce
  const int index = model->inspector().index();
  ASSERT_GE(index, 0);
  const Vec3d p_before = model->system().state().position(static_cast<std::size_t>(index));
  const Vec3d v_before = model->system().state().velocity(static_cast<std::size_t>(index));
  model->update(1.0 / 60);
  const auto& bounce = model->inspector().last_bounce();
  ASSERT_TRUE(bounce.has_value());
  EXPECT_EQ(model->inspector().steps_since_bounce(), 0);
  const auto& o = model->obstacle(bounce->obstacle);
  const auto& q = model->system().parameters();
  // After Euler: p + dt·v (the bounce is tested there), n = unit(p − c).
  const Vec3d p = p_before + q.dt * v_before;
  expect_near(bounce->position, p, 1e-12, "where");
  const Vec3d n = (p - o.center) / length(p - o.center);
  expect_near(bounce->normal, n, 1e-12, "normal");
  const Vec3d v = bounce->v_in;
  EXPECT_LT(dot(v, n), 0.0);  // moving into the sphere
  const Vec3d vn = dot(v, n) * n, vt = v - vn;
  expect_near(bounce->v_n, vn, 1e-12, "v_n");
  expect_near(bounce->v_t, vt, 1e-12, "v_t");
  EXPECT_NEAR(dot(bounce->v_t, n), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(bounce->restitution, 0.45);
  expect_near(bounce->v_out, vt - 0.45 * vn, 1e-12, "v_t - c v_n");
  // The simulation's particle left with that velocity (one obstacle hit: the default ones are apart).
  expect_near(model->system().state().velocity(static_cast<std::size_t>(index)), bounce->v_out, 1e-12, "simulated");
}

TEST(ParticlesModel, TrailHoldsThePositionsOfTheLastSteps) {
  auto model = model_with({"count=100", "warmup=10", "steps_per_frame=2", "inspect.trail=5"});
  model->update(1.0 / 60);
  std::size_t index = 0;  // one that lives through the test (no re-emission restarting its trail)
  while (model->system().state().life[index] < 30) ++index;
  model->controls().set("inspect.particle=" + std::to_string(index));
  std::vector<Vec3d> seen;
  for (int frame = 0; frame < 6; ++frame) {
    model->update(1.0 / 60);
    seen.push_back(model->system().state().position(index));
  }
  const auto& trail = model->inspector().trail();
  ASSERT_EQ(trail.size(), 6u);  // the current position and the 5 before it, one per step
  EXPECT_EQ(trail.back(), seen.back());
  EXPECT_EQ(trail[trail.size() - 3], seen[seen.size() - 2]);  // two steps a frame
  EXPECT_EQ(trail[trail.size() - 5], seen[seen.size() - 3]);
}

TEST(ParticlesModel, PicksTheParticleNearestTheRay) {
  particles::ParticleState s;
  s.resize(3);
  s.set_position(0, {0, 0, -5});
  s.set_position(1, {0.3, 0, -5});
  s.set_position(2, {0.01, 0.02, 5});                                            // behind the ray's origin
  const Ray ray{{0, 0, 0}, {0.3 / std::sqrt(25.09), 0, -5 / std::sqrt(25.09)}};  // straight at particle 1
  EXPECT_EQ(ParticleInspector::pick(s, ray, 0.01), 1);
  const Ray between{{0, 0, 0}, normalize(Vec3d{0.15, 0, -5})};
  EXPECT_EQ(ParticleInspector::pick(s, between, 0.01), -1);  // 0.03 rad from both
  EXPECT_EQ(ParticleInspector::pick(s, {{0, 0, 0}, {0, 0, 1}}, 0.01), 2);
}

// Shift-drag: the point grabbed on the sphere moves in the plane through it facing the camera, and
// the centre keeps its offset from that point.
TEST(ParticlesModel, DraggedObstacleMovesInThePlaneFacingTheCamera) {
  auto model = model_with({"count=10"});
  const Vec3d eye = model->camera().eye();
  const Vec3d centre = model->obstacle(1).center;
  const double radius = model->obstacle(1).radius;
  const Vec3d towards = normalize(centre - eye);
  ASSERT_TRUE(model->begin_obstacle_drag({eye, towards}));
  EXPECT_EQ(model->dragged_obstacle(), 1);
  const Vec3d grabbed = centre - radius * towards;  // the front of the sphere
  const Vec3d forward = normalize(ParticlesCamera::kSceneCentre - eye);
  // The cursor moves to where the point 0.5 above the centre (in the centre's plane) shows.
  const Vec3d target = centre + Vec3d{0, 0.5, 0} - dot(Vec3d{0, 0.5, 0}, forward) * forward;
  model->drag_obstacle({eye, normalize(target - eye)});
  const Vec3d under_cursor = eye + (target - eye) * (dot(grabbed - eye, forward) / dot(target - eye, forward));
  expect_near(model->obstacle(1).center, under_cursor + radius * towards, 1e-9, "moved");
  EXPECT_NEAR(dot(model->obstacle(1).center - eye, forward), dot(centre - eye, forward), 1e-9);
  model->end_obstacle_drag();
  EXPECT_EQ(model->dragged_obstacle(), -1);
  EXPECT_FALSE(model->begin_obstacle_drag({eye, -forward}));  // looking away: nothing hit
}

// The quantised colours (a table of 1025 samples) against the ramp itself: within one colour unit.
TEST(ParticleColors, TableMatchesTheRampWithinOneUnit) {
  particles::ParticleState s;
  s.resize(2000);
  Rng rng(7);
  for (std::size_t i = 0; i < s.size(); ++i)
    s.set_velocity(i, {rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6)}),
        s.life[i] = static_cast<int>(i % 450);
  ParticleColors colors;
  std::vector<std::uint8_t> out;
  for (const ColorBy by : {ColorBy::Speed, ColorBy::Age}) {
    colors.fill(s, by, 8.0, 450, nullptr, 0, out);
    ASSERT_EQ(out.size(), 8 * s.size());
    int worst = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double f = by == ColorBy::Speed ? length(s.velocity(i)) / 8.0 : 1.0 - s.life[i] / 450.0;
      const Rgba c = by == ColorBy::Speed ? speed_color(f) : age_color(f);
      const std::uint8_t* got = &out[8 * i];
      for (const int d : {got[4] - c.r, got[5] - c.g, got[6] - c.b, got[7] - c.a}) worst = std::max(worst, std::abs(d));
      EXPECT_EQ(got[3], got[7] / 4);  // the tail fades
    }
    EXPECT_LE(worst, 1);
  }
}

TEST(ParticlesModel, DumpsTheInspectedParticle) {
  ParticlesModel model(test_lab_context());
  model.controls().set("count=50");
  model.controls().set("inspect.particle=3");
  model.update(1.0 / 60);
  const std::string dump = inspected_json(model);
  EXPECT_NE(dump.find("\"particles\":50"), std::string::npos) << dump;
  EXPECT_NE(dump.find("\"inspected\":{\"index\":3"), std::string::npos) << dump;
}

// `cglab particles run --curve FILE` runs the lab's Bézier animation exactly
// (docs/reference.md, "Particles"): the lab's model, with no warm-up so that both start from
// the first emission, after F frames of one step each holds the same particles, bit for bit, as
// the command after F steps with the same curve, seed and count.
TEST(ParticlesModel, CurveRunOfTheCommandIsTheLabsAnimation) {
  auto model = model_with({"warmup=0", "count=500", "steps_per_frame=1", "k1=40"});
  constexpr int kFrames = 120;
  for (int i = 0; i < kFrames; ++i) model->update(1.0 / 60.0);
  const particles::ParticleState& in_lab = model->system().state();
  const auto r =
      cglab::testing::run_cglab("particles run --curve '" CGLAB_SOURCE_DIR
                                "/assets/curves/particles_animation.curve' --set count=500 --set k1=40 --steps " +
                                    std::to_string(kFrames),
                                ::testing::TempDir() + "curve_run");
  ASSERT_EQ(r.status, 0) << r.err;
  const particles::ParticleState from_cli = particles::parse_state_csv("stdout", r.out);
  ASSERT_EQ(from_cli.size(), in_lab.size());
  int differing = 0;
  for (std::size_t i = 0; i < in_lab.size(); ++i)
    differing += from_cli.px[i] != in_lab.px[i] || from_cli.py[i] != in_lab.py[i] || from_cli.pz[i] != in_lab.pz[i] ||
                 from_cli.vx[i] != in_lab.vx[i] || from_cli.life[i] != in_lab.life[i];
  EXPECT_EQ(differing, 0);
  // The animation matters: without --curve the command's particles are elsewhere.
  const auto still =
      cglab::testing::run_cglab("particles run --set count=500 --set k1=40 --steps " + std::to_string(kFrames),
                                ::testing::TempDir() + "curve_run");
  ASSERT_EQ(still.status, 0);
  EXPECT_NE(still.out, r.out);
}

// The count slider ends where the memory budget does (core/memory_budget.h): 296 bytes a
// particle (its state and its state-CSV line), at most 10^6; before, 10^6 whatever the budget.
TEST(ParticlesModel, TheCountSliderEndsAtTheMemoryBudget) {
  const std::uint64_t saved = memory_budget();
  set_memory_budget(std::uint64_t(1) << 20);
  const auto model = model_with({});
  EXPECT_EQ(model->controls().find_parameter("count")->max, (1 << 20) / 296);
  EXPECT_THROW(model->controls().set("count", "4000"), Error);
  set_memory_budget(std::uint64_t(1) << 40);
  EXPECT_EQ(model_with({})->controls().find_parameter("count")->max, 1000000);
  set_memory_budget(saved);
}

}  // namespace
}  // namespace cglab
