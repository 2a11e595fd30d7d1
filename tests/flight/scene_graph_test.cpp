// The flight scene graph (one transform per edge) and the ground shadow projection, against
// independent compositions.
#include <gtest/gtest.h>

#include <map>

#include "flight/flight_scene.h"
#include "flight/matrix_expect.h"

namespace cglab::flight {
namespace {

using flight_test::matrices_near;

const helicopter::Model& model() {
  static const helicopter::Model m = helicopter::make_helicopter_model();
  return m;
}

// Accumulated transform (camera -> node) of every node, composing edges from the root.
std::map<std::string, Mat4d> accumulated(const std::vector<SceneNode>& nodes) {
  std::map<std::string, Mat4d> out;
  std::vector<Mat4d> total(nodes.size());
  std::vector<int> parent(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const std::size_t c : nodes[i].children) parent[c] = static_cast<int>(i);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    total[i] = parent[i] < 0 ? nodes[i].edge : total[static_cast<std::size_t>(parent[i])] * nodes[i].edge;
    out[nodes[i].path] = total[i];
  }
  return out;
}

TEST(FlightScene, GraphHasTheContractPathsAndOneTransformPerEdge) {
  FlightScene scene(model());
  scene.helicopters[0].yaw(30);
  scene.helicopters[1].move_part(model(), model().find("door"), 45);
  scene.helicopters[1].move_part(model(), model().find("mast"), 10);
  scene.helicopters[1].move_part(model(), model().find("rotor"), 77);
  const auto nodes = scene.graph();
  ASSERT_EQ(nodes[0].path, "world");
  ASSERT_EQ(nodes.size(), 1 + 2 * model().parts.size());
  const auto m = accumulated(nodes);
  for (const char* path :
       {"world", "heli0", "heli1", "heli0/door", "heli1/mast", "heli1/mast/rotor", "heli0/tail_rotor"})
    EXPECT_EQ(m.count(path), 1u) << path;
  const Mat4d view = scene.view();
  EXPECT_TRUE(matrices_near(m.at("world"), view, 0));
  EXPECT_TRUE(matrices_near(m.at("heli1"), view * scene.helicopters[1].pose, 1e-12));
  // heli1/mast/rotor = heli1 · T(mast) · Rx(10°) · T(rotor) · Ry(77°), written out.
  const auto& mast = model().parts[model().find("mast")];
  const auto& rotor = model().parts[model().find("rotor")];
  const Mat4d expected = view * scene.helicopters[1].pose * mast.attachment * flight_test::about_x(10) *
                         rotor.attachment * flight_test::about_y(77);
  EXPECT_TRUE(matrices_near(m.at("heli1/mast/rotor"), expected, 1e-12));
  const auto& door = model().parts[model().find("door")];
  EXPECT_TRUE(matrices_near(m.at("heli1/door"),
                            view * scene.helicopters[1].pose * door.attachment * flight_test::about_y(45), 1e-12));
}

TEST(FlightScene, FollowedBodyIsSeenAtCInverseTimesItsRotation) {
  FlightScene scene(model());
  scene.helicopters[1].pitch(25);
  scene.helicopters[1].roll(-40);
  scene.camera.follows = 1;
  const auto m = accumulated(scene.graph());
  const Mat4d c = flight_test::camera_c(scene.camera.azimuth_deg, scene.camera.elevation_deg, scene.camera.distance);
  const Mat4d rotation_only = Mat4d::from_linear(scene.helicopters[1].pose.linear());
  EXPECT_TRUE(matrices_near(c * m.at("heli1"), rotation_only, 1e-12));
  EXPECT_TRUE(matrices_near(m.at("world") * flight_test::position_only(scene.helicopters[1].pose) * c,
                            Mat4d::identity(), 1e-12));
  scene.camera.chase = true;
  EXPECT_TRUE(matrices_near(c * accumulated(scene.graph()).at("heli1"), Mat4d::identity(), 1e-12));
}

TEST(FlightScene, ShadowMatrixProjectsAlongLightRaysOntoTheGround) {
  LightState light;
  light.position = {2, 9, -1};
  Ground ground;
  const Mat4d s = shadow_matrix(light, ground);
  for (const Vec3d p : {Vec3d{0, 3, 0}, Vec3d{-4, 1, 5}, Vec3d{3, 7.5, 2}}) {
    const Vec4d h = s * Vec4d(p, 1);
    const Vec3d q = h.xyz() / h.w;
    // The ray from the light through p meets y = 0 at t = L.y / (L.y − p.y).
    const double t = light.position.y / (light.position.y - p.y);
    const Vec3d expected = light.position + (p - light.position) * t;
    EXPECT_NEAR(distance(q, expected), 0, 1e-9);
    EXPECT_NEAR(q.y, 0, 1e-12);
  }
}

TEST(FlightScene, HeightRangeBoundsEveryPosedVertexAndTheLowestGatesTheShadow) {
  FlightScene scene(model());
  scene.helicopters[1].roll(70);
  scene.helicopters[1].move_part(model(), model().find("mast"), 15);
  for (int k = 0; k < 2; ++k) {
    const auto& h = scene.helicopters[static_cast<std::size_t>(k)];
    double top = -1e9, bottom = 1e9;  // brute force: every vertex through its part's transform
    for (std::size_t i = 0; i < model().parts.size(); ++i)
      for (const auto& s : model().parts[i].surfaces)
        for (const auto& v : s.mesh.vertices) {
          const double y = transform_point(h.pose * model().part_to_body(i, h.angles_deg), Vec3d(v.position)).y;
          top = std::max(top, y);
          bottom = std::min(bottom, y);
        }
    EXPECT_GE(scene.highest_point(k), top - 1e-9);
    EXPECT_LE(scene.highest_point(k), top + 0.6);  // boxes are loose only by part-sized margins
    EXPECT_LE(scene.lowest_point(k), bottom + 1e-9);
    scene.light.position.y = top + 0.8;
    EXPECT_TRUE(scene.casts_ground_shadow(k));
    // The light inside the helicopter's height: the part below it still casts a shadow.
    scene.light.position.y = (top + bottom) / 2;
    EXPECT_TRUE(scene.casts_ground_shadow(k));
    scene.light.position.y = scene.lowest_point(k) - 0.1;
    EXPECT_FALSE(scene.casts_ground_shadow(k));
  }
}

TEST(FlightScene, LightTermsSwitchToBlack) {
  LightState light;
  light.specular = false;
  EXPECT_EQ(light.specular_rgba().x, 0.f);
  EXPECT_GT(light.diffuse_rgba().x, 0.f);
  EXPECT_GT(light.ambient_rgba().x, 0.f);
  EXPECT_EQ(light.ambient_rgba().w, 1.f);
}

TEST(FlightScene, ResetRestoresTheStart) {
  FlightScene scene(model());
  const Mat4d start = scene.helicopters[0].pose;
  scene.helicopters[0].forward(3);
  scene.camera.distance = 30;
  scene.light.position.x += 4;
  scene.reset();
  EXPECT_TRUE(matrices_near(scene.helicopters[0].pose, start, 0));
  EXPECT_EQ(scene.camera.distance, CameraState{}.distance);
  EXPECT_EQ(scene.light.position, LightState{}.position);
}

}  // namespace
}  // namespace cglab::flight
