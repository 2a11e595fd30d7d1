// The particles lab with a student's library (docs/exercises.md): a correct student's euler_step
// and bounce drive the simulation and agree with cglab's step; a bounce without the v·n < 0 test
// departs at the first particle that is inside an obstacle while leaving it (found here from the
// geometry, not from the lab), and the simulation takes the student's velocity; a library that
// crashes mid-batch leaves the lab on cglab's step with a note that says so.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "labs/particles/model/particles_model.h"
#include "labs/particles/model/particles_student.h"
#include "student_context.h"

namespace cglab {
namespace {

// Three particles before a step: one in free space, then two inside obstacle 0 (centre c, radius
// R), the first moving out of it (v·n > 0: no bounce by the rule), the second into it.
struct ThreeParticles {
  particles::ParticleParameters q;
  particles::ParticleState before;
  ThreeParticles() {
    q.dt = 0.01;
    q.obstacles = {{{0, 0, 0}, 1.0}};
    before.resize(3);
    const Vec3d p[3] = {{5, 5, 5}, {0.5, 0, 0}, {0, 0.5, 0}}, v[3] = {{1, 0, 0}, {2, 0, 0}, {0, -2, 0}};
    for (std::size_t i = 0; i < 3; ++i) {
      before.set_position(i, p[i]);
      before.set_velocity(i, v[i]);
      before.mass[i] = 1.0;
      before.life[i] = 50;
    }
  }
};

ParticlesStudent student(const std::string& library) {
  const LabContext context = student_context(library);
  return ParticlesStudent(context.student_library, context.student_runner);
}

TEST(ParticlesLabStudent, ACorrectStudentsStepIsUsedAndAgrees) {
  ThreeParticles setup;
  ParticlesStudent correct = student("libstudent_particles_0.so");
  particles::ParticleState after = setup.before;
  after.vx[2] = 99;  // what cglab stepped does not matter: the student's step replaces it
  correct.step(setup.q, setup.before, after, {});
  EXPECT_TRUE(correct.used());
  EXPECT_FALSE(correct.divergence()) << correct.divergence()->message;
  ASSERT_EQ(correct.notes().size(), 2u);
  EXPECT_EQ(correct.notes()[0], "euler_step: yours");
  // Particle 2 entering the sphere: v_y = -2 + dt a_y, then reflected with c = 0.6.
  EXPECT_GT(after.vy[2], 0);
  EXPECT_NEAR(after.py[2], 0.5 - 0.02, 1e-12);
}

TEST(ParticlesLabStudent, ABounceWithoutTheLeavingTestIsMarkedAtTheParticleLeavingTheObstacle) {
  ThreeParticles setup;
  ParticlesStudent wrong = student("libstudent_particles_2.so");
  particles::ParticleState after = setup.before;
  wrong.step(setup.q, setup.before, after, {});
  ASSERT_TRUE(wrong.divergence());
  EXPECT_EQ(wrong.divergence()->particle, 1u);
  EXPECT_EQ(wrong.divergence()->function, "bounce");
  EXPECT_NE(wrong.divergence()->message.find("particle 1, bounce:"), std::string::npos) << wrong.divergence()->message;
  EXPECT_LT(after.vx[1], 0);  // the student's wrong bounce turned it back: the lab uses it
}

TEST(ParticlesLabStudent, ARemittedParticleIsLeftToCglab) {
  ThreeParticles setup;
  ParticlesStudent wrong = student("libstudent_particles_2.so");
  particles::ParticleState after = setup.before;
  after.vx[1] = 7;
  const std::vector<std::uint32_t> emitted = {1};
  wrong.step(setup.q, setup.before, after, emitted);
  EXPECT_FALSE(wrong.divergence());
  EXPECT_EQ(after.vx[1], 7);
}

TEST(ParticlesLabStudent, ACrashMidBatchLeavesTheLabOnCglabsStep) {
  ThreeParticles setup;
  ParticlesStudent crashing = student("libstudent_misbehaving_1.so");
  particles::ParticleState after = setup.before;
  crashing.step(setup.q, setup.before, after, {});
  EXPECT_FALSE(crashing.used());
  ASSERT_FALSE(crashing.notes().empty());
  EXPECT_NE(crashing.notes()[0].find("crashed (signal 11"), std::string::npos) << crashing.notes()[0];
  EXPECT_EQ(after.vx[0], setup.before.vx[0]);       // cglab's (here: untouched) state stays
  crashing.step(setup.q, setup.before, after, {});  // not tried again
  EXPECT_NE(crashing.notes()[0].find("stays on its own"), std::string::npos) << crashing.notes()[0];
}

TEST(ParticlesLabStudent, TheLabRunsTheStudentsStep) {
  ParticlesModel reference(test_lab_context());
  ParticlesModel with_student(student_context("libstudent_particles_0.so"));
  ParticlesModel with_wrong(student_context("libstudent_particles_2.so"));
  for (auto* model : {&reference, &with_student, &with_wrong}) {
    model->controls().set("count=2000");
    for (int frame = 0; frame < 20; ++frame) model->update(0);
  }
  ASSERT_TRUE(with_student.has_student());
  ASSERT_TRUE(with_student.student()->used());
  EXPECT_FALSE(with_student.student()->divergence());
  const auto& a = reference.system().state();
  const auto& b = with_student.system().state();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a.vx[i], b.vx[i], 1e-9 * (1 + std::abs(a.vx[i]))) << i;
  // The wrong bounce is what the lab simulates: a particle leaving an obstacle is turned back.
  ASSERT_TRUE(with_wrong.student()->divergence());
  EXPECT_EQ(with_wrong.student()->divergence()->function, "bounce");
  const std::size_t marked = with_wrong.student()->divergence()->particle;
  EXPECT_NE(with_wrong.system().state().velocity(marked), a.velocity(marked));
  EXPECT_NE(with_wrong.status().find("first divergence: particle " + std::to_string(marked)), std::string::npos)
      << with_wrong.status();
}

// The animated curve from the student's bezier_samples: a correct student's samples move the
// emitter as cglab's walker does; forward differences without c·δ in the first difference depart
// at sample 1 of segment 0 (the first sample past P1, where c = 3(P2 - P1) enters), and the
// emitter follows the student's wrong samples — unless the view is cglab's.
TEST(ParticlesLabStudent, TheAnimatedCurveUsesTheStudentsBezierSamples) {
  ParticlesModel reference(test_lab_context());
  ParticlesModel correct(student_context("libstudent_particles_0.so"));
  ParticlesModel wrong(student_context("libstudent_particles_3.so"));
  ParticlesModel wrong_in_reference_view(student_context("libstudent_particles_3.so"));
  wrong_in_reference_view.controls().set("view=reference");
  for (auto* model : {&reference, &correct, &wrong, &wrong_in_reference_view}) {
    model->controls().set("count=200");
    for (int frame = 0; frame < 5; ++frame) model->update(0);
  }
  ASSERT_GT(reference.walker()->step(), 1);
  bool c_enters = false;  // segment 0's coefficient of t is not zero everywhere
  for (double c : reference.curve()->coefficients(0)[2]) c_enters = c_enters || std::abs(c) > 1e-6;
  ASSERT_TRUE(c_enters);
  const Vec3d cglab_emitter = reference.system().parameters().emitter;
  EXPECT_EQ(correct.student()->curve_note(), "bezier_samples: yours");
  EXPECT_FALSE(correct.student()->curve_divergence()) << correct.student()->curve_divergence()->message;
  EXPECT_LT(length(correct.system().parameters().emitter - cglab_emitter), 1e-9);
  ASSERT_TRUE(wrong.student()->curve_divergence());
  EXPECT_EQ(wrong.student()->curve_divergence()->segment, 0u);
  EXPECT_EQ(wrong.student()->curve_divergence()->sample, 1);
  EXPECT_NE(wrong.student()->curve_divergence()->message.find("segment 0, bezier_samples: sample j = 1 (t = "),
            std::string::npos)
      << wrong.student()->curve_divergence()->message;
  EXPECT_GT(length(wrong.system().parameters().emitter - cglab_emitter), 1e-6);
  EXPECT_NE(wrong.status().find("curve: segment 0"), std::string::npos) << wrong.status();
  EXPECT_EQ(wrong_in_reference_view.system().parameters().emitter, cglab_emitter);
}

}  // namespace
}  // namespace cglab
