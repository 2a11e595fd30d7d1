// Contract-JSON checks against the hand-derived answers (see homework_expected.h).
#include "homework_expected.h"

#include <set>

#include "support/json_reader.h"

namespace cglab::homework::test {

using cglab::testing::Json;

namespace {

Vec3d as_vec(const Json& v) {
  EXPECT_EQ(v.array.size(), 3u);
  return {v[0].number, v[1].number, v[2].number};
}

void expect_matrix(const Json& m, const Mat4d& want, const char* what) {
  ASSERT_EQ(m.array.size(), 4u) << what;
  for (std::size_t r = 0; r < 4; ++r) {
    ASSERT_EQ(m[r].array.size(), 4u) << what;
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_NEAR(m[r][k].number, want(int(r), int(k)), tol) << what << " " << r << "," << k;
  }
}

void expect_points(const Json& v, const Points& want, const char* what) {
  ASSERT_EQ(v.array.size(), 3u) << what;
  for (std::size_t i = 0; i < 3; ++i) expect_vec(as_vec(v[i]), want[i], what);
}

}  // namespace

void check_contract_json(const std::string& text) {
  const Json j = cglab::testing::JsonParser::parse(text);
  const Expected e;
  std::set<std::string> keys;
  for (const auto& [k, v] : j.object) keys.insert(k);
  EXPECT_EQ(keys,
            (std::set<std::string>{"vA", "vB", "len_vA", "len_vB", "n", "dot_n_vA", "dot_n_vB", "n_unit", "vA_unit",
                                   "vB_unit", "T", "translated", "rotation", "rotated", "rotate_then_translate"}));
  expect_vec(as_vec(j["vA"]), e.vA, "vA");
  expect_vec(as_vec(j["vB"]), e.vB, "vB");
  EXPECT_NEAR(j["len_vA"].number, e.len_vA, tol);
  EXPECT_NEAR(j["len_vB"].number, e.len_vB, tol);
  expect_vec(as_vec(j["n"]), e.n, "n");
  EXPECT_EQ(j["dot_n_vA"].number, 0);
  EXPECT_EQ(j["dot_n_vB"].number, 0);
  expect_vec(as_vec(j["n_unit"]), e.n_unit, "n_unit");
  expect_vec(as_vec(j["vA_unit"]), e.vA_unit, "vA_unit");
  expect_vec(as_vec(j["vB_unit"]), e.vB_unit, "vB_unit");
  expect_matrix(j["T"], e.T, "T");
  expect_points(j["translated"], e.translated, "translated");
  const Json& rot = j["rotation"];
  std::set<std::string> rotation_keys;
  for (const auto& [k, v] : rot.object) rotation_keys.insert(k);
  EXPECT_EQ(rotation_keys,
            (std::set<std::string>{"matrix", "xyz_fixed_deg", "axis", "angle_deg", "expmap", "quaternion"}));
  expect_matrix(rot["matrix"], e.R, "rotation.matrix");
  expect_vec(as_vec(rot["xyz_fixed_deg"]), {0, e.angle_deg, 0}, "xyz_fixed_deg");
  expect_vec(as_vec(rot["axis"]), {0, 1, 0}, "axis");
  EXPECT_NEAR(rot["angle_deg"].number, e.angle_deg, 1e-10);
  EXPECT_NEAR(rot["angle_deg"].number, 63.43494882292201, 1e-10);
  expect_vec(as_vec(rot["expmap"]), {0, theta, 0}, "expmap");
  ASSERT_EQ(rot["quaternion"].array.size(), 4u);
  EXPECT_NEAR(rot["quaternion"][0].number, e.q.w, tol);
  EXPECT_NEAR(rot["quaternion"][1].number, e.q.x, tol);
  EXPECT_NEAR(rot["quaternion"][2].number, e.q.y, tol);
  EXPECT_NEAR(rot["quaternion"][3].number, e.q.z, tol);
  expect_points(j["rotated"], e.rotated, "rotated");
  expect_points(j["rotate_then_translate"], e.rotate_then_translate, "rotate_then_translate");
}

}  // namespace cglab::homework::test
