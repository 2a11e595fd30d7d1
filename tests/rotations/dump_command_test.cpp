// `cglab rotations dump` as docs/reference.md specifies it, run as a separate process (CGLAB_BINARY):
// the JSON keys and their shapes, the stored states against independent Eigen compositions of the
// inputs, each modelview = view · T(position) · R, and one-line errors for bad input.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "reference_rotations.h"
#include "support/json_reader.h"
#include "support/run_command.h"

namespace cglab {
namespace {

namespace ref = rotations::reference;
using testing::Json;
using testing::JsonParser;

std::string scratch() {
  return (std::filesystem::temp_directory_path() / ("cglab-rotations-dump-" + std::to_string(::getpid()))).string();
}

Eigen::Matrix4d matrix(const Json& j) {
  EXPECT_EQ(j.size(), 4u);
  Eigen::Matrix4d m;
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(j[r].size(), 4u);
    for (std::size_t c = 0; c < 4; ++c) m(static_cast<int>(r), static_cast<int>(c)) = j[r][c].number;
  }
  return m;
}

Json dump(const std::string& inputs, const std::string& extra = "--json") {
  const auto result = testing::run_cglab("rotations dump --input '" + inputs + "' " + extra, scratch());
  EXPECT_EQ(result.status, 0) << result.err;
  return JsonParser::parse(result.out);
}

TEST(RotationsDump, FollowsTheContractForRandomInputs) {
  for (unsigned seed : {2u, 5u, 13u}) {
    const auto steps = ref::random_steps(seed, 12);
    const Json j = dump(ref::names(steps));
    ASSERT_EQ(j["inputs"].size(), steps.size());
    for (std::size_t k = 0; k < steps.size(); ++k) EXPECT_EQ(j["inputs"][k].string, ref::name(steps[k]));
    const Eigen::Matrix4d view = matrix(j["view"]);
    EXPECT_LT((view.topLeftCorner<3, 3>().transpose() * view.topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-5)
        << "the view is a rigid camera transform";

    const Json& h = j["helicopters"];
    ASSERT_EQ(h.size(), 4u);
    const char* schemes[] = {"euler", "local-matrix", "world-matrix", "quaternion"};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(h[i]["scheme"].string, schemes[i]);

    double sums[3] = {0, 0, 0};
    for (const auto& s : steps) sums[s.axis] += 15 * s.sign;
    ASSERT_EQ(h[0]["angles_deg"].size(), 3u);
    for (std::size_t a = 0; a < 3; ++a) EXPECT_EQ(h[0]["angles_deg"][a].number, sums[a]);

    const Eigen::Matrix4d local = matrix(h[1]["matrix"]), world = matrix(h[2]["matrix"]);
    EXPECT_LT((local.topLeftCorner<3, 3>() - ref::local(steps)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((world.topLeftCorner<3, 3>() - ref::world(steps)).cwiseAbs().maxCoeff(), 1e-12);
    for (const auto* m : {&local, &world}) {
      const Eigen::Vector3d column4 = m->topRightCorner<3, 1>();
      EXPECT_EQ(column4, Eigen::Vector3d::Zero()) << "stored orientations hold no position";
      EXPECT_EQ(m->row(3), (Eigen::RowVector4d(0, 0, 0, 1)));
    }

    ASSERT_EQ(h[3]["quaternion"].size(), 4u);
    Eigen::Quaterniond q_ref = Eigen::Quaterniond::Identity();
    for (const auto& s : steps) q_ref = q_ref * Eigen::Quaterniond(ref::turn(s));
    const Eigen::Vector4d q(h[3]["quaternion"][0].number, h[3]["quaternion"][1].number, h[3]["quaternion"][2].number,
                            h[3]["quaternion"][3].number);
    EXPECT_LT((q - Eigen::Vector4d(q_ref.w(), q_ref.x(), q_ref.y(), q_ref.z())).cwiseAbs().maxCoeff(), 1e-12)
        << "[w, x, y, z]";

    // Each modelview is view · T(position) · R with the positions forming the rectangle.
    const Eigen::Matrix3d rotations[4] = {ref::euler(steps), ref::local(steps), ref::world(steps), ref::local(steps)};
    Eigen::Vector3d p[4];
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Matrix4d modeling = view.inverse() * matrix(h[i]["modelview"]);
      p[i] = modeling.topRightCorner<3, 1>();
      EXPECT_LT((modeling.topLeftCorner<3, 3>() - rotations[i]).cwiseAbs().maxCoeff(), 1e-4) << schemes[i];
    }
    EXPECT_LT(p[0].norm(), 1e-4);
    EXPECT_LT(std::abs(p[1].y()) + std::abs(p[1].z()), 1e-4);
    EXPECT_GT(p[1].x(), 1.0);
    EXPECT_LT((p[3] - (p[1] + p[2] - p[0])).norm(), 1e-4);
    EXPECT_LT(std::abs((p[1] - p[0]).dot(p[2] - p[0])), 1e-3);
  }
}

TEST(RotationsDump, NoInputsIsTheIdentityAndJsonIsTheDefault) {
  const Json j = dump("", "");
  EXPECT_EQ(j["inputs"].size(), 0u);
  EXPECT_EQ(j["helicopters"][3]["quaternion"][0].number, 1.0);
  EXPECT_EQ(matrix(j["helicopters"][1]["matrix"]), Eigen::Matrix4d::Identity());
}

TEST(RotationsDump, BadInputIsAOneLineError) {
  for (const char* bad : {"rotations dump --input '+W'", "rotations dump --input '+X 15'", "rotations frobnicate",
                          "rotations dump --size 0x0"}) {
    const auto r = testing::run_cglab(bad, scratch());
    EXPECT_GT(r.status, 0) << bad;
    EXPECT_LT(r.status, 128) << bad;
    EXPECT_EQ(r.err.rfind("cglab: ", 0), 0u) << bad << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(RotationsShot, TakesTheSameActionNamesAndShowsTheTurn) {
  const std::string base = scratch();
  const auto actions = testing::run_cglab("shot rotations --list-actions", base);
  ASSERT_EQ(actions.status, 0) << actions.err;
  for (const char* name : {"+X\n", "-X\n", "+Y\n", "-Y\n", "+Z\n", "-Z\n"})
    EXPECT_NE(actions.out.find(name), std::string::npos) << name;
  const std::string still = base + "-still.png", turned = base + "-turned.png";
  ASSERT_EQ(testing::run_cglab("shot rotations --size 96x64 -o '" + still + "'", base).status, 0);
  ASSERT_EQ(testing::run_cglab("shot rotations --size 96x64 -o '" + turned + "' --input '+X +Y'", base).status, 0);
  const std::string a = testing::read_whole_file(still), b = testing::read_whole_file(turned);
  EXPECT_GT(a.size(), 100u);
  EXPECT_NE(a, b) << "the inputs must change the picture";
  std::remove(still.c_str());
  std::remove(turned.c_str());
}

}  // namespace
}  // namespace cglab
