// The flight lab's model without GL or EGL: the contract's actions exist and change the
// state they name, no key acts twice, the teaching views have keys and --set names
// (docs/teaching-views.md), a mouse drag turns the follow camera at 0.4°/px, and the model's half of the dump
// (camera, scene) holds C = Rd·Re·Td from its definition and T = the followed position.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "flight/matrix_expect.h"
#include "labs/flight/model/flight_model.h"
#include "support/json_reader.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

Mat4d matrix(const testing::Json& j) {
  Mat4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)].number;
  return m;
}

TEST(FlightModel, DeclaresTheContractsActionsAndNoKeyTwice) {
  FlightModel model(test_lab_context());
  std::vector<std::string> required = {"camera.azimuth+",  "camera.azimuth-",  "camera.elevation+", "camera.elevation-",
                                       "camera.distance+", "camera.distance-", "camera.follow",     "light.x+",
                                       "light.x-",         "light.y+",         "light.y-",          "light.z+",
                                       "light.z-",         "light.ambient",    "light.diffuse",     "light.specular"};
  for (const char* k : {"heli0", "heli1"})
    for (const char* a : {"pitch", "yaw", "roll", "forward"})
      for (const char* sign : {"+", "-"}) required.push_back(std::string(k) + "." + a + sign);
  for (const auto& name : required) EXPECT_NE(model.controls().find_action(name), nullptr) << name;
  std::vector<std::string> keys;
  for (const Action& a : model.controls().actions())
    if (!a.key.empty()) keys.push_back(a.key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << "a key bound to two actions";
  const std::pair<const char*, const char*> views[] = {
      {"k", "view.stack.toggle"}, {"f", "view.camera.toggle"}, {"v", "view.stencil.next"}};
  for (const auto& [key, name] : views) {
    const Action* a = model.controls().find_action_by_key(key);
    ASSERT_NE(a, nullptr) << key;
    EXPECT_EQ(a->name, name);
  }
}

TEST(FlightModel, ActionsChangeTheStateTheyName) {
  FlightModel model(test_lab_context());
  const Mat4d start = model.scene().helicopters[1].pose, other = model.scene().helicopters[0].pose;
  model.controls().invoke_all("heli1.yaw+ heli1.yaw+");
  // Two 5° yaws post-multiply the pose: about the helicopter's own y axis.
  EXPECT_TRUE(flight_test::matrices_near(model.scene().helicopters[1].pose, start * flight_test::about_y(10), 1e-12));
  EXPECT_EQ(model.scene().helicopters[0].pose, other) << "heliK.* moves helicopter K only";
  const double before = model.scene().light.position.y;
  model.controls().invoke("light.y+");
  EXPECT_DOUBLE_EQ(model.scene().light.position.y, before + flight::LightState::kStep);
  EXPECT_FALSE(model.show_stack());
  model.controls().invoke("view.stack.toggle");
  EXPECT_TRUE(model.show_stack());
  model.controls().set("view.stencil=full");
  EXPECT_EQ(model.stencil_view(), FlightModel::kStencilFull);
  model.controls().invoke("view.stencil.next");
  EXPECT_EQ(model.stencil_view(), FlightModel::kStencilOff);
}

TEST(FlightModel, DragTurnsTheFollowCameraAtFourTenthsOfADegreePerPixel) {
  FlightModel model(test_lab_context());
  const double azimuth = model.scene().camera.azimuth_deg, elevation = model.scene().camera.elevation_deg;
  model.drag_camera(25, -10);
  EXPECT_NEAR(model.scene().camera.azimuth_deg, azimuth - 10, 1e-12);
  EXPECT_NEAR(model.scene().camera.elevation_deg, elevation + 4, 1e-12);
  const double distance = model.scene().camera.distance;
  model.zoom_camera(1);
  EXPECT_NEAR(model.scene().camera.distance, distance * 0.9, 1e-12);
}

TEST(FlightModel, DumpHalfHoldsTheCameraFromItsDefinitionAndTheScene) {
  FlightModel model(test_lab_context());
  model.controls().invoke_all("camera.follow camera.elevation+ heli1.forward+");
  JsonWriter writer;
  writer.begin_object();
  model.inspect(writer);
  model.inspect_scene(writer);
  writer.end_object();
  const testing::Json json = testing::JsonParser::parse(writer.str());
  const testing::Json& camera = json["camera"];
  EXPECT_EQ(camera["follows"].number, 1);
  const double az = camera["azimuth_deg"].number, el = camera["elevation_deg"].number, d = camera["distance"].number;
  EXPECT_TRUE(flight_test::matrices_near(matrix(camera["C"]), flight_test::camera_c(az, el, d), 1e-12));
  const Mat4d pose = matrix(json["helicopters"][1]["pose"]);
  Mat4d t = Mat4d::identity();
  t.set_translation(pose.translation());
  EXPECT_TRUE(flight_test::matrices_near(matrix(camera["T"]), t, 0));
  EXPECT_EQ(json["helicopters"].array.size(), 2u);
  EXPECT_EQ(json["ground_y"].number, model.scene().ground.y);
  EXPECT_TRUE(json["light"]["specular"].boolean);
}

}  // namespace
}  // namespace cglab
