// The homework solution against values derived by hand (independently of the code):
//   vA = (12, 0, −6), |vA| = √180; vB = (0, 9, 0), |vB| = 9; n = vA × vB = (54, 0, 108) (z > 0, toward
//   the reader); n̂ = (1, 0, 2)/√5, v̂A = (2, 0, −1)/√5; T = translate(−20, −3, 3); P0' = (−12, 0, 6),
//   P1' = 0, P2' = (−12, 9, 6); Ry(θ) with tan θ = 12/6 = 2, cos θ = 1/√5, sin θ = 2/√5, which sends
//   P0' to (0, 0, 6√5); q = (cos θ/2, 0, sin θ/2, 0) with cos θ/2 = √((1 + 1/√5)/2);
//   T·R·P0 = (14/√5 − 20, 0, 3 − 13/√5), T·R·P1 = (14/√5 − 20, 0, 3 − 43/√5), T·R·P2 = (14/√5 − 20, 9, 3 − 13/√5).
// Checked on the Solution, on the JSON text, and on the real `cglab homework` output.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "homework/homework.h"
#include "homework/homework_report.h"
#include "homework_expected.h"
#include "support/json_reader.h"

namespace cglab::homework {
namespace {

using namespace cglab::homework::test;
using cglab::testing::Json;

TEST(HomeworkSolution, MatchesTheHandDerivedAnswers) {
  const Expected e;
  const Solution s = solve();
  expect_vec(s.vA, e.vA, "vA");
  expect_vec(s.vB, e.vB, "vB");
  EXPECT_NEAR(s.len_vA, e.len_vA, tol);
  EXPECT_EQ(s.len2_vA, 180);
  EXPECT_NEAR(s.len_vB, e.len_vB, tol);
  EXPECT_TRUE(s.n_is_vA_cross_vB);  // its z = 12·9 > 0: toward the reader
  expect_vec(s.n, e.n, "n");
  EXPECT_EQ(s.dot_n_vA, 0);
  EXPECT_EQ(s.dot_n_vB, 0);
  expect_vec(s.n_unit, e.n_unit, "n_unit");
  expect_vec(s.vA_unit, e.vA_unit, "vA_unit");
  expect_vec(s.vB_unit, e.vB_unit, "vB_unit");
  EXPECT_EQ(s.T, e.T);
  for (std::size_t i = 0; i < 3; ++i) {
    expect_vec(s.translated[i], e.translated[i], "translated");
    expect_vec(s.rotated[i], e.rotated[i], "rotated");
    expect_vec(s.rotate_then_translate[i], e.rotate_then_translate[i], "rotate_then_translate");
  }
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.R(r, k), e.R(r, k), tol) << r << "," << k;
  EXPECT_NEAR(s.angle, theta, tol);
  EXPECT_NEAR(s.edge_tangent, 2, tol);
  EXPECT_NEAR(s.alternative_angle, theta - 3.14159265358979323846, tol);
  EXPECT_NEAR(s.xyz_fixed.x, 0, tol);
  EXPECT_NEAR(s.xyz_fixed.y, theta, tol);
  EXPECT_NEAR(s.xyz_fixed.z, 0, tol);
  expect_vec(s.axis_angle.axis, {0, 1, 0}, "axis");
  EXPECT_NEAR(s.axis_angle.angle, theta, tol);
  expect_vec(s.expmap.v, {0, theta, 0}, "expmap");
  EXPECT_NEAR(s.quaternion.w, e.q.w, tol);
  EXPECT_NEAR(s.quaternion.x, e.q.x, tol);
  EXPECT_NEAR(s.quaternion.y, e.q.y, tol);
  EXPECT_NEAR(s.quaternion.z, e.q.z, tol);
}

// The solver is general: for any triangle with P0, P1 at one height (the homework's premise) the
// normal faces +z and is perpendicular, P1 goes to the origin and P0 onto the positive z axis.
TEST(HomeworkSolution, HoldsForOtherTrianglesWithALevelBottomEdge) {
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const double y = rng.uniform(-5, 5);
    const Points p{Vec3d(rng.uniform(-9, 9), y, rng.uniform(-9, 9)), Vec3d(rng.uniform(-9, 9), y, rng.uniform(-9, 9)),
                   Vec3d(rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9))};
    Solution s;
    try {
      s = solve(p);
    } catch (const Error&) {
      continue;  // a degenerate or edge-on draw
    }
    ASSERT_GT(s.n.z, 0);
    ASSERT_NEAR(dot(s.n, s.vA), 0, 1e-9);
    ASSERT_NEAR(dot(s.n, s.vB), 0, 1e-9);
    ASSERT_LT(length(s.translated[1]), 1e-12);
    ASSERT_NEAR(s.rotated[0].x, 0, 1e-9);
    ASSERT_NEAR(s.rotated[0].y, 0, 1e-9);
    ASSERT_NEAR(s.rotated[0].z, length(p[0] - p[1]), 1e-9);
    ASSERT_LE(std::abs(s.angle), 3.14159265358979323846);
  }
}

TEST(HomeworkSolution, RefusesPointsOutsideThePremise) {
  EXPECT_THROW(solve({Vec3d(0, 0, 0), Vec3d(1, 1, 1), Vec3d(2, 2, 2)}), Error);     // degenerate
  EXPECT_THROW(solve({Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(0, 0, 1)}), Error);     // edge-on to the reader
  EXPECT_THROW(solve({Vec3d(8, 3, 3), Vec3d(20, 4, -3), Vec3d(8, 12, 3)}), Error);  // P0, P1 at different y
}

TEST(HomeworkJson, HasTheContractKeysAndTheHandDerivedValues) {
  const std::string text = to_json(solve());
  check_contract_json(text);
  // A negative zero (the y of vA × vB is (−6)·0 − 12·0 = −0) is printed as 0.
  EXPECT_EQ(text.find("-0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0]"), std::string::npos) << text;
}

TEST(HomeworkJson, NumbersRoundTripAtFullPrecision) {
  const Solution s = solve();
  const Json j = cglab::testing::JsonParser::parse(to_json(s));
  EXPECT_EQ(j["len_vA"].number, s.len_vA);  // %.17g: bit-exact
  EXPECT_EQ(j["rotation"]["quaternion"][0].number, s.quaternion.w);
}

TEST(HomeworkText, ShowsEveryQuestionWithNumbersFromTheLibrary) {
  const std::string text = worked_text(solve());
  for (const char* q : {"1)", "2)", "3)", "4)", "5)", "6)", "7)", "8)", "9)"})
    EXPECT_NE(text.find(std::string("\n") + q), std::string::npos) << q;
  for (const char* part : {"a)", "b)", "c)", "d)", "e)"})
    EXPECT_NE(text.find(std::string("\n   ") + part), std::string::npos) << part;
  char angle[32];
  std::snprintf(angle, sizeof angle, "%.6g°", 63.43494882292201);
  for (const std::string& s :
       {std::string("sqrt(180)"), std::string("(54, 0, 108)"), std::string(angle), std::string("toward the reader"),
        std::string("(-12, 0, 6)"), std::string("POSITIVE z axis"), std::string("negative z axis")})
    EXPECT_NE(text.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace cglab::homework
