// `cglab flight dump` (docs/reference.md, "Flight") run as a program: every node's modelview, read back
// from GL, against an independent composition from the printed camera, poses and joint angles
// and the model's attachments; and every required action changing exactly what it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "flight/matrix_expect.h"
#include "helicopter/helicopter_model.h"
#include "support/json_reader.h"
#include "support/run_command.h"

namespace cglab::flight {
namespace {

using flight_test::matrices_near;
using testing::Json;

constexpr double kGlTolerance = 2e-4;  // modelviews come back from GL as floats

const helicopter::Model& model() {
  static const helicopter::Model m = helicopter::make_helicopter_model();
  return m;
}

Mat4d matrix(const Json& j) {
  Mat4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].number;
  return m;
}

struct Dump {
  Json json;
  std::map<std::string, Mat4d> nodes;
  std::vector<std::string> order;
  Mat4d pose(int k) const { return matrix(json["helicopters"][static_cast<std::size_t>(k)]["pose"]); }
  double angle(int k, const std::string& path) const {
    for (const auto& p : json["helicopters"][static_cast<std::size_t>(k)]["parts"].array)
      if (p["path"].string == path) return p["angle_deg"].number;
    throw std::runtime_error("no part " + path);
  }
  double camera(const char* key) const { return json["camera"][key].number; }
};

Dump dump(const std::string& inputs) {
  const auto result =
      testing::run_cglab("flight dump --size 96x64 --input '" + inputs + "'", ::testing::TempDir() + "flight_dump");
  EXPECT_EQ(result.status, 0) << result.err;
  Dump d;
  d.json = testing::JsonParser::parse(result.out);
  for (const auto& n : d.json["nodes"].array) {
    EXPECT_EQ(d.nodes.count(n["path"].string), 0u) << "node listed twice: " << n["path"].string;
    d.nodes[n["path"].string] = matrix(n["modelview"]);
    d.order.push_back(n["path"].string);
  }
  return d;
}

std::string parent_path(const std::string& path) { return path.substr(0, path.rfind('/')); }

// Checks every node of a dump against the composition written out from its own printed state.
void expect_nodes_compose(const Dump& d) {
  const int follows = static_cast<int>(d.camera("follows"));
  ASSERT_FALSE(d.json["camera"]["chase"].boolean);
  const Mat4d c = flight_test::camera_c(d.camera("azimuth_deg"), d.camera("elevation_deg"), d.camera("distance"));
  const Mat4d t = flight_test::position_only(d.pose(follows));
  const Mat4d& world = d.nodes.at("world");
  EXPECT_TRUE(matrices_near(world * t * c, Mat4d::identity(), kGlTolerance)) << "world is not (T·C)^-1";
  for (int k = 0; k < 2; ++k) {
    const std::string heli = "heli" + std::to_string(k);
    ASSERT_EQ(d.nodes.count(heli), 1u);
    EXPECT_TRUE(matrices_near(d.nodes.at(heli), world * d.pose(k), kGlTolerance)) << heli;
    for (std::size_t p = 1; p < model().parts.size(); ++p) {
      const helicopter::Part& part = model().parts[p];
      const std::string path = heli + "/" + part.path;
      ASSERT_EQ(d.nodes.count(path), 1u) << path;
      const Mat4d joint = Mat4d::from_linear(rotation3_axis_angle(part.joint.axis, radians(d.angle(k, part.path))));
      EXPECT_TRUE(
          matrices_near(d.nodes.at(path), d.nodes.at(parent_path(path)) * part.attachment * joint, kGlTolerance))
          << path;
      // A subpart's origin is not its body's origin.
      EXPECT_GT(distance(d.nodes.at(path).translation(), d.nodes.at(heli).translation()), 0.3) << path;
    }
  }
  // The followed body is drawn at C⁻¹ times its own rotation: C · modelview = R (no translation).
  const Mat4d followed = d.nodes.at("heli" + std::to_string(follows));
  EXPECT_TRUE(matrices_near(c * followed, Mat4d::from_linear(d.pose(follows).linear()), kGlTolerance));
  EXPECT_EQ(d.nodes.size(), 1 + 2 * model().parts.size());
  EXPECT_EQ(d.order.front(), "world");
}

TEST(FlightDump, DefaultFrameNodesComposeAsTheContractSays) {
  const Dump d = dump("");
  expect_nodes_compose(d);
  EXPECT_EQ(d.camera("follows"), 0);
  // At the start nothing is rotated, so the followed body is at exactly C⁻¹.
  const Mat4d c = flight_test::camera_c(d.camera("azimuth_deg"), d.camera("elevation_deg"), d.camera("distance"));
  EXPECT_TRUE(matrices_near(c * d.nodes.at("heli0"), Mat4d::identity(), kGlTolerance));
}

TEST(FlightDump, NodesComposeAfterFlyingBothAndFollowingTheSecond) {
  expect_nodes_compose(
      dump("heli0.yaw+ heli0.yaw+ heli0.pitch+ heli0.forward+ heli1.roll- heli1.forward+ heli1.forward+ "
           "heli1.pitch- heli1.door+ heli1.mast+ heli1.rotor+ heli0.tail_rotor- camera.follow "
           "camera.azimuth+ camera.elevation- camera.distance+"));
  expect_nodes_compose(
      dump("heli0.roll+ heli0.roll+ heli0.yaw- heli0.mast- heli0.rotor+ heli0.rotor+ camera.azimuth- "
           "camera.azimuth- camera.elevation+ camera.distance-"));
}

TEST(FlightDump, ChaseCameraTurnsWithTheHelicopter) {
  const auto result =
      testing::run_cglab("flight dump --size 96x64 --set camera.chase=true --input 'heli0.yaw+ heli0.pitch+'",
                         ::testing::TempDir() + "flight_chase");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json j = testing::JsonParser::parse(result.out);
  const Mat4d c = flight_test::camera_c(j["camera"]["azimuth_deg"].number, j["camera"]["elevation_deg"].number,
                                        j["camera"]["distance"].number);
  for (const auto& n : j["nodes"].array)
    if (n["path"].string == "heli0") {
      EXPECT_TRUE(matrices_near(c * matrix(n["modelview"]), Mat4d::identity(), kGlTolerance));
    }
}

// Signed change of an angle in degrees, wrapped to (−180, 180].
double angle_change(double before, double after) {
  double d = std::fmod(after - before, 360.0);
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  return d;
}

TEST(FlightDump, EveryRequiredActionChangesWhatItNames) {
  const std::vector<std::string> pose_actions = {"pitch+", "pitch-", "yaw+",     "yaw-",
                                                 "roll+",  "roll-",  "forward+", "forward-"};
  const std::vector<std::string> camera_actions = {"camera.azimuth+",   "camera.azimuth-",  "camera.elevation+",
                                                   "camera.elevation-", "camera.distance+", "camera.distance-",
                                                   "camera.follow"};
  const std::vector<std::string> light_moves = {"light.x+", "light.x-", "light.y+", "light.y-", "light.z+", "light.z-"};
  const std::vector<std::string> toggles = {"light.ambient", "light.diffuse", "light.specular"};
  std::vector<std::string> part_names;
  for (const auto& p : model().parts)
    if (p.parent >= 0 && p.joint.movable()) part_names.push_back(p.name);
  ASSERT_GE(part_names.size(), 3u);
  // Open the doors first, so door- has room to move.
  const std::string prefix = "heli0.door+ heli0.door+ heli1.door+ heli1.door+ heli0.mast+ heli1.mast+ ";
  const Dump base = dump(prefix);
  const std::size_t batches = 2 * part_names.size();
  for (std::size_t i = 0; i < batches; ++i) {
    // One action of each independent kind per run, so each effect can be told apart.
    const std::string a0 = pose_actions[i % 8], a1 = pose_actions[(i + 3) % 8];
    const std::string p0 = part_names[i / 2] + (i % 2 ? "-" : "+");
    const std::string p1 = part_names[(i / 2 + 1) % part_names.size()] + (i % 2 ? "+" : "-");
    std::string inputs = prefix + "heli0." + a0 + " heli1." + a1 + " heli0." + p0 + " heli1." + p1;
    if (i < camera_actions.size()) inputs += " " + camera_actions[i];
    if (i < light_moves.size()) inputs += " " + light_moves[i];
    if (i < toggles.size()) inputs += " " + toggles[i];
    SCOPED_TRACE(inputs);
    const Dump d = dump(inputs);

    // Pose actions: the change, seen in the helicopter's own frame, is the named local motion.
    for (int k = 0; k < 2; ++k) {
      const std::string& a = k == 0 ? a0 : a1;
      const Mat4d local = rigid_inverse(base.pose(k)) * d.pose(k);
      const double sign = a.back() == '+' ? 1 : -1;
      const std::string what = a.substr(0, a.size() - 1);
      if (what == "forward") {
        EXPECT_TRUE(matrices_near(Mat4d::from_linear(local.linear()), Mat4d::identity(), 1e-12)) << a;
        EXPECT_NEAR(local(0, 3), 0, 1e-12);
        EXPECT_NEAR(local(1, 3), 0, 1e-12);
        EXPECT_LT(sign * local(2, 3), -1e-3) << a << ": forward+ moves along local -z";
      } else {
        EXPECT_NEAR(distance(local.translation(), Vec3d{}), 0, 1e-12) << a;
        // Angle of the local rotation about its axis; the other two axes stay put.
        const double angle = what == "pitch" ? std::atan2(local(2, 1), local(1, 1))
                             : what == "yaw" ? std::atan2(local(0, 2), local(2, 2))
                                             : std::atan2(local(1, 0), local(0, 0));
        EXPECT_GT(sign * angle, 1e-3) << a;
        const Mat4d expected = what == "pitch" ? flight_test::about_x(degrees(angle))
                               : what == "yaw" ? flight_test::about_y(degrees(angle))
                                               : flight_test::about_z(degrees(angle));
        EXPECT_TRUE(matrices_near(local, expected, 1e-12)) << a << " is not a turn about the local axis";
      }
    }
    // Subpart actions: the joint angle moves in the named direction and the node's modelview
    // relative to its parent changes.
    for (int k = 0; k < 2; ++k) {
      const std::string& p = k == 0 ? p0 : p1;
      const std::string name = p.substr(0, p.size() - 1);
      const std::string path = model().parts[model().find(name)].path;
      const double sign = p.back() == '+' ? 1 : -1;
      EXPECT_GT(sign * angle_change(base.angle(k, path), d.angle(k, path)), 1e-6) << p;
      const std::string node = "heli" + std::to_string(k) + "/" + path;
      const Mat4d before = rigid_inverse(base.nodes.at(parent_path(node))) * base.nodes.at(node);
      const Mat4d after = rigid_inverse(d.nodes.at(parent_path(node))) * d.nodes.at(node);
      EXPECT_FALSE(matrices_near(before, after, 1e-3)) << node << " did not move";
    }
    // Camera actions.
    if (i < camera_actions.size()) {
      const std::string& a = camera_actions[i];
      if (a == "camera.follow") {
        EXPECT_EQ(d.camera("follows"), 1);
      } else {
        const std::string key = a.substr(7, a.size() - 8) + (a.find("distance") != std::string::npos ? "" : "_deg");
        const double sign = a.back() == '+' ? 1 : -1;
        EXPECT_GT(sign * (d.camera(key.c_str()) - base.camera(key.c_str())), 1e-6) << a;
      }
    } else {
      for (const char* key : {"azimuth_deg", "elevation_deg", "distance", "follows"})
        EXPECT_EQ(d.camera(key), base.camera(key));
    }
    // Light moves along one world axis; toggles flip one term.
    const Json& light = d.json["light"];
    const Json& light0 = base.json["light"];
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const double change = light["position"][axis].number - light0["position"][axis].number;
      double expected_sign = 0;
      if (i < light_moves.size() && light_moves[i][6] == "xyz"[axis])
        expected_sign = light_moves[i].back() == '+' ? 1 : -1;
      if (expected_sign == 0) {
        EXPECT_EQ(change, 0) << axis;
      } else {
        EXPECT_GT(expected_sign * change, 1e-6) << light_moves[i];
      }
    }
    for (std::size_t t = 0; t < toggles.size(); ++t) {
      const std::string key = toggles[t].substr(6);
      EXPECT_EQ(light[key].boolean, i == t ? !light0[key].boolean : light0[key].boolean) << key;
    }
    expect_nodes_compose(d);
  }
}

// Lowest world y over every vertex of helicopter k's model, posed from the dump's own pose and
// joint angles (each part at its parent's frame · attachment · R(axis, angle)).
double lowest_vertex_y(const Dump& d, int k) {
  std::vector<Mat4d> to_world(model().parts.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < model().parts.size(); ++p) {
    const helicopter::Part& part = model().parts[p];
    to_world[p] = part.parent < 0
                      ? d.pose(k)
                      : to_world[static_cast<std::size_t>(part.parent)] * part.attachment *
                            Mat4d::from_linear(rotation3_axis_angle(part.joint.axis, radians(d.angle(k, part.path))));
    for (const auto& surface : part.surfaces)
      for (const auto& v : surface.mesh.vertices)
        lowest = std::min(lowest, transform_point(to_world[p], Vec3d(v.position)).y);
  }
  return lowest;
}

std::string repeated(const std::string& action, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += action + " ";
  return out;
}

// docs/reference.md, "Flight": the dump gives ground_y, and flying down into the ground stops there —
// at 45 degrees, nose straight down, with the door and mast turned on the ground — with every vertex of the model (and
// so the pose) above ground_y, yet close to it (the helicopter did come down).
TEST(FlightDump, FlyingIntoTheGroundStopsWithTheWholeModelAboveIt) {
  const std::string inputs = repeated("heli0.pitch-", 9) + repeated("heli0.forward+", 60) +  // 45 degrees nose down
                             repeated("heli1.pitch-", 18) + repeated("heli1.roll+", 9) +  // nose straight down, turned
                             repeated("heli1.forward+", 30) + repeated("heli1.door+", 6) + repeated("heli1.mast-", 4) +
                             repeated("heli1.forward+", 30);
  const Dump d = dump(inputs);
  ASSERT_TRUE(d.json["ground_y"].type == Json::Type::Number) << "no ground_y in the dump";
  const double ground = d.json["ground_y"].number;
  for (int k = 0; k < 2; ++k) {
    const double lowest = lowest_vertex_y(d, k);
    EXPECT_GE(lowest, ground) << "heli" << k;
    EXPECT_LT(lowest, ground + 0.5) << "heli" << k << " never reached the ground";
    EXPECT_GE(d.pose(k)(1, 3), ground) << "heli" << k;
  }
}

TEST(FlightDump, ListActionsNamesEveryRequiredAction) {
  const auto result = testing::run_cglab("flight dump --list-actions", ::testing::TempDir() + "flight_list");
  ASSERT_EQ(result.status, 0) << result.err;
  std::set<std::string> names;
  std::size_t start = 0;
  while (start < result.out.size()) {
    const std::size_t end = result.out.find('\n', start);
    names.insert(result.out.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  std::vector<std::string> required = {"camera.azimuth+",  "camera.azimuth-",  "camera.elevation+", "camera.elevation-",
                                       "camera.distance+", "camera.distance-", "camera.follow",     "light.x+",
                                       "light.x-",         "light.y+",         "light.y-",          "light.z+",
                                       "light.z-",         "light.ambient",    "light.diffuse",     "light.specular"};
  for (const char* k : {"heli0", "heli1"})
    for (const char* a : {"pitch+", "pitch-", "yaw+", "yaw-", "roll+", "roll-", "forward+", "forward-"})
      required.push_back(std::string(k) + "." + a);
  for (const auto& r : required) EXPECT_EQ(names.count(r), 1u) << r;
  // The shot command lists the same actions.
  const auto shot = testing::run_cglab("shot flight --list-actions", ::testing::TempDir() + "flight_list_shot");
  EXPECT_EQ(shot.status, 0);
  EXPECT_EQ(shot.out, result.out);
}

TEST(FlightDump, UnknownActionIsRefusedWithAMessage) {
  const auto result =
      testing::run_cglab("flight dump --input 'heli0.pitch+ heli7.loop'", ::testing::TempDir() + "flight_bad");
  EXPECT_GT(result.status, 0);
  EXPECT_LT(result.status, 128);
  EXPECT_NE(result.err.find("heli7.loop"), std::string::npos) << result.err;
  const auto wrong = testing::run_cglab("flight render", ::testing::TempDir() + "flight_bad2");
  EXPECT_GT(wrong.status, 0);
  EXPECT_LT(wrong.status, 128);
}

}  // namespace
}  // namespace cglab::flight
