// The flight lab with a student's library (docs/exercises.md): a correct student's C, T and S are
// what the lab draws with and agree with flight/follow_camera.h; a student whose Re turns by
// +elevation is drawn with its own (wrong) viewing transform and the divergence names C; the
// reference view draws cglab's; a library that crashes leaves the lab on cglab's matrices with a
// note saying so.
#include <gtest/gtest.h>

#include <string>

#include "flight/light_and_ground.h"
#include "labs/flight/model/flight_model.h"
#include "student_context.h"

namespace cglab {
namespace {

double largest_difference(const Mat4d& a, const Mat4d& b) {
  double d = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a(r, c) - b(r, c)));
  return d;
}

TEST(FlightLabStudent, ACorrectStudentsMatricesAreDrawnAndAgree) {
  FlightModel model(student_context("libstudent_flight_0.so"));
  model.controls().set("camera.elevation=25");
  model.update(0.1);
  ASSERT_EQ(model.student_notes().size(), 2u);
  EXPECT_EQ(model.student_notes()[0], "follow_camera: yours");
  EXPECT_EQ(model.student_notes()[1], "shadow_matrix: yours");
  EXPECT_FALSE(model.student_divergence()) << *model.student_divergence();
  EXPECT_LT(largest_difference(model.viewing_transform(), model.scene().view()), 1e-9);
  // S up to a factor: where it sends a point above the ground.
  const Vec4d p(0.5, 1.5, -0.3, 1);
  const Vec4d got = model.drawn_shadow_matrix() * p,
              want = flight::shadow_matrix(model.scene().light, model.scene().ground) * p;
  EXPECT_NEAR(got.x / got.w, want.x / want.w, 1e-9);
  EXPECT_NEAR(got.z / got.w, want.z / want.w, 1e-9);
}

TEST(FlightLabStudent, ReByPlusElevationIsDrawnAndNamedAsC) {
  FlightModel model(student_context("libstudent_flight_1.so"));
  model.controls().set("camera.elevation=25");
  model.update(0.1);
  ASSERT_TRUE(model.student_divergence());
  EXPECT_EQ(model.student_divergence()->rfind("C: C = Rd Re Td (azimuth", 0), 0u) << *model.student_divergence();
  EXPECT_GT(largest_difference(model.viewing_transform(), model.scene().view()), 0.1);
  model.controls().set("view=reference");
  EXPECT_EQ(largest_difference(model.viewing_transform(), model.scene().view()), 0.0);
}

TEST(FlightLabStudent, ACrashLeavesTheLabOnCglabsMatrices) {
  FlightModel model(student_context("libstudent_misbehaving_1.so"));
  model.update(0.1);
  ASSERT_FALSE(model.student_notes().empty());
  EXPECT_NE(model.student_notes()[0].find("follow_camera: cglab's (yours crashed (signal 11"), std::string::npos)
      << model.student_notes()[0];
  EXPECT_EQ(largest_difference(model.viewing_transform(), model.scene().view()), 0.0);
  model.update(0.1);  // not tried again
  EXPECT_NE(model.student_notes()[0].find("stays on its own"), std::string::npos) << model.student_notes()[0];
}

}  // namespace
}  // namespace cglab
