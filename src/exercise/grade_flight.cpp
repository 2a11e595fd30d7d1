// The flight battery (Assignment 3): the follow camera's C and T from the helicopter's pose and
// the camera's parameters, compared with flight/follow_camera.h to 1e-6; the ground-shadow
// matrix, compared with flight/light_and_ground.h by where it sends points (a projection is
// defined up to a factor: the projected points must agree to 1e-6).
#include <cmath>
#include <string>
#include <vector>

#include "exercise/grader.h"
#include "flight/follow_camera.h"
#include "flight/light_and_ground.h"

namespace cglab::exercise {
namespace {

constexpr double kTolerance = 1e-6;

struct PoseSpec {
  Vec3d position;
  double yaw = 0, pitch = 0, roll = 0;  // degrees
  Mat4d matrix() const {
    return translation(position) * rotation_y(radians(yaw)) * rotation_x(radians(pitch)) * rotation_z(radians(roll));
  }
};

void check_camera(StudentCalls& student, const flight::CameraState& camera, const PoseSpec& pose) {
  std::vector<double> arguments = {camera.azimuth_deg, camera.elevation_deg, camera.distance, camera.chase ? 1.0 : 0.0};
  const Mat4d pose_matrix = pose.matrix();
  put_matrix(arguments, pose_matrix);
  const auto out = student.call("follow_camera", std::move(arguments));
  const std::string setting = "azimuth " + number_text(camera.azimuth_deg) + ", elevation " +
                              number_text(camera.elevation_deg) + ", distance " + number_text(camera.distance);
  std::string mismatch = matrix_mismatch(get_matrix(out, 0), flight::camera_offset(camera), kTolerance);
  if (!mismatch.empty()) throw CaseFailure{"C = Rd Re Td (" + setting + "): " + mismatch};
  mismatch = matrix_mismatch(get_matrix(out, 16), flight::camera_frame(camera, pose_matrix), kTolerance);
  if (!mismatch.empty())
    throw CaseFailure{std::string("T (") +
                      (camera.chase ? "chasing: the whole pose" : "the helicopter's position only") +
                      ", helicopter at " + vec_text(pose.position) + " yaw " + number_text(pose.yaw) + " pitch " +
                      number_text(pose.pitch) + " roll " + number_text(pose.roll) + "): " + mismatch};
}

void check_shadow(StudentCalls& student, const Vec3d& light, double ground_y) {
  std::vector<double> arguments = {light.x, light.y, light.z, ground_y};
  const Mat4d got = get_matrix(student.call("shadow_matrix", std::move(arguments)), 0);
  flight::LightState light_state;
  light_state.position = light;
  flight::Ground ground;
  ground.y = ground_y;
  const Mat4d want = flight::shadow_matrix(light_state, ground);
  const Vec3d points[] = {{0, ground_y + 1, 0}, {2, ground_y + 0.5, -1}, {-1.5, ground_y + 2, 3}, {0.3, ground_y, 0.7}};
  for (const Vec3d& p : points) {
    const Vec4d g = got * Vec4d(p, 1.0), w = want * Vec4d(p, 1.0);
    const Vec3d expected = w.xyz() / w.w;
    const std::string where =
        "the shadow of " + vec_text(p) + " (light " + vec_text(light) + ", ground y = " + number_text(ground_y) + ")";
    if (!(std::abs(g.w) > 1e-12)) throw CaseFailure{where + " has w = 0, the rule gives " + vec_text(expected)};
    const Vec3d projected = g.xyz() / g.w;
    if (!close_enough(projected.x, expected.x, kTolerance) || !close_enough(projected.y, expected.y, kTolerance) ||
        !close_enough(projected.z, expected.z, kTolerance))
      throw CaseFailure{where + " is " + vec_text(projected) + ", the rule gives " + vec_text(expected)};
  }
}

flight::CameraState camera(double azimuth, double elevation, double distance, bool chase) {
  flight::CameraState c;
  c.azimuth_deg = azimuth;
  c.elevation_deg = elevation;
  c.distance = distance;
  c.chase = chase;
  return c;
}

void add_camera(std::vector<GradeCase>& cases, std::string name, flight::CameraState c, PoseSpec pose) {
  cases.push_back({std::move(name), 1, [c, pose](StudentCalls& s) { check_camera(s, c, pose); }});
}

void add_shadow(std::vector<GradeCase>& cases, std::string name, Vec3d light, double ground_y) {
  cases.push_back({std::move(name), 1, [light, ground_y](StudentCalls& s) { check_shadow(s, light, ground_y); }});
}

void spec_cases(std::vector<GradeCase>& cases) {
  add_camera(cases, "camera 1 (the lab's start, helicopter at the origin)", camera(35, 18, 13, false), {});
  add_camera(cases, "camera 2 (azimuth and elevation 0)", camera(0, 0, 10, false), {{1, 2, 3}});
  add_camera(cases, "camera 3 (helicopter moved and yawed: T does not turn)", camera(35, 18, 13, false),
             {{3, 2, -5}, 30, 0, 0});
  add_camera(cases, "camera 4 (below the helicopter)", camera(-60, -25, 8, false), {{-2, 4, 1}, 0, 10, 0});
  add_camera(cases, "camera 5 (chasing a pitched and rolled helicopter)", camera(20, 30, 15, true),
             {{1, 3, -2}, 45, 15, -20});
  add_shadow(cases, "shadow 1 (the lab's light)", {1, 7.5, 3.5}, 0);
  add_shadow(cases, "shadow 2 (the ground below the origin)", {-3, 10, 2}, -1.5);
  add_shadow(cases, "shadow 3 (the light straight above)", {0, 6, 0}, 0);
}

void random_cases(std::vector<GradeCase>& cases, Rng& rng) {
  for (int i = 1; i <= 6; ++i) {
    const PoseSpec pose{{rng.uniform(-5, 5), rng.uniform(0, 5), rng.uniform(-5, 5)},
                        rng.uniform(-180, 180),
                        rng.uniform(-40, 40),
                        rng.uniform(-40, 40)};
    add_camera(cases, "random camera " + std::to_string(i),
               camera(rng.uniform(-180, 180), rng.uniform(-80, 80), rng.uniform(3, 40), i % 3 == 0), pose);
  }
  for (int i = 1; i <= 4; ++i) {
    const double ground_y = rng.uniform(-3, 1);
    add_shadow(cases, "random shadow " + std::to_string(i),
               {rng.uniform(-6, 6), ground_y + rng.uniform(4, 12), rng.uniform(-6, 6)}, ground_y);
  }
}

bool file_case(std::vector<GradeCase>& cases, const CaseLine& line) {
  const std::string keyword(line.keyword());
  if (keyword == "camera") {
    line.expect(11, "camera AZIMUTH ELEVATION DISTANCE follow|chase X Y Z YAW PITCH ROLL");
    const std::string mode(line.line.tokens[4]);
    if (mode != "follow" && mode != "chase")
      line.input.fail(line.line.number, "expected follow or chase, found " + quote_token(mode));
    const double elevation = line.number(2), distance = line.number(3);
    if (std::abs(elevation) > 89) line.input.fail(line.line.number, "the elevation must lie within -89 .. 89");
    if (distance <= 0) line.input.fail(line.line.number, "the distance must be > 0");
    add_camera(cases, line.where() + " camera", camera(line.number(1), elevation, distance, mode == "chase"),
               {{line.number(5), line.number(6), line.number(7)}, line.number(8), line.number(9), line.number(10)});
    return true;
  }
  if (keyword == "shadow") {
    line.expect(5, "shadow LIGHT_X LIGHT_Y LIGHT_Z GROUND_Y");
    const Vec3d light{line.number(1), line.number(2), line.number(3)};
    const double ground_y = line.number(4);
    if (!(light.y > ground_y + 2.5)) line.input.fail(line.line.number, "the light must be over 2.5 above the ground");
    add_shadow(cases, line.where() + " shadow", light, ground_y);
    return true;
  }
  return false;
}

}  // namespace

const LabBattery& flight_battery() {
  static const LabBattery battery{spec_cases, random_cases, file_case, "camera shadow"};
  return battery;
}

}  // namespace cglab::exercise
