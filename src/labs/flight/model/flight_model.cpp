// See flight_model.h. The controls are declared here, once: the panel, keys, --set, --input,
// --list-actions and record/replay all come from them (core/controls.h).
#include "labs/flight/model/flight_model.h"

#include <cstdio>

#include "core/counted.h"
#include "core/math/orbit.h"

namespace cglab {

namespace {
constexpr double kPoseStepDeg = 5, kForwardStep = 0.5;
constexpr double kAzimuthStep = 10, kElevationStep = 5, kDistanceStep = 1;
}  // namespace

FlightModel::FlightModel(LabContext context)
    : LabModel(std::move(context)), model_(helicopter::make_helicopter_model()), scene_(model_) {
  declare_controls();
  if (!context_.student_library.empty()) {
    student_ = std::make_unique<exercise::StudentLibrary>(
        exercise::StudentOptions{exercise::Lab::flight, context_.student_library, context_.student_runner, 1024});
    controls_.choice("view", &view_, {"reference", "student", "difference"},
                     "with --student: cglab's camera and shadow, the student's follow_camera and shadow_matrix, or "
                     "the student's with cglab's camera and shadow beside");
    sync_student();
  }
}

void FlightModel::declare_controls() {
  auto& c = controls_;
  auto& cam = scene_.camera;
  c.integer("controlled", &controlled_, 0, flight::FlightScene::kHelicopters - 1, "which helicopter the keys fly");
  c.number("camera.azimuth", &cam.azimuth_deg, -360, 360, "camera azimuth about the followed helicopter (degrees)");
  c.number("camera.elevation", &cam.elevation_deg, flight::CameraState::kMinElevation,
           flight::CameraState::kMaxElevation, "camera elevation above the helicopter (degrees)");
  c.number("camera.distance", &cam.distance, flight::CameraState::kMinDistance, flight::CameraState::kMaxDistance,
           "camera distance from the helicopter");
  c.integer("camera.follows", &cam.follows, 0, flight::FlightScene::kHelicopters - 1,
            "which helicopter the camera follows");
  c.boolean("camera.chase", &cam.chase, "the camera also turns with the helicopter (off: it only translates with it)");
  c.vector3("light.position", &scene_.light.position, -30, 30, "point light position in world coordinates");
  c.boolean("axes", &show_axes_, "draw the world and helicopter body axes");
  c.boolean("axes.parts", &show_part_axes_, "also draw every subpart's local axes");
  c.boolean("textures", &textures_, "texture the fuselages and the ground (GL_MODULATE)");
  c.boolean("shadows", &shadows_, "planar projected shadows on the ground");
  c.boolean("shadows.stencil", &stencil_, "stencil the shadows (off: see double darkening and spill past the ground)");
  c.number("shadows.alpha", &shadow_alpha_, 0, 1, "how much a shadow darkens the ground");
  c.number("camera.fovy", &fovy_deg_, 10, 120, "vertical field of view (degrees)");

  // Flying: the keys act on the controlled helicopter, heliK.* on helicopter K.
  struct PoseAction {
    const char* name;
    const char* key_plus;
    const char* key_minus;
    void (flight::HelicopterState::*turn)(double);
    double step;
    const char* what;
  };
  const PoseAction pose_actions[] = {
      {"pitch", "s", "w", &flight::HelicopterState::pitch, kPoseStepDeg, "pitch about local x (+: nose up)"},
      {"yaw", "a", "d", &flight::HelicopterState::yaw, kPoseStepDeg, "yaw about local y (+: nose left)"},
      {"roll", "q", "e", &flight::HelicopterState::roll, kPoseStepDeg, "roll about local z"},
      {"forward", "Up", "Down", &flight::HelicopterState::forward, kForwardStep, "move along the nose (local -z)"},
  };
  for (const auto& a : pose_actions)
    for (const int sign : {1, -1}) {
      const std::string suffix = sign > 0 ? "+" : "-";
      const double step = sign * a.step;
      const auto turn = a.turn;
      c.action(std::string(a.name) + suffix, sign > 0 ? a.key_plus : a.key_minus,
               std::string(a.what) + " (controlled helicopter)",
               [this, turn, step] { scene_.fly(controlled_, turn, step); });
      for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
        c.action(flight::FlightScene::helicopter_path(k) + "." + a.name + suffix, "",
                 std::string(a.what) + ", helicopter " + std::to_string(k),
                 [this, turn, step, k] { scene_.fly(k, turn, step); });
    }
  c.action("select", "Tab", "fly the other helicopter",
           [this] { controlled_ = (controlled_ + 1) % flight::FlightScene::kHelicopters; });
  c.mouse("left-drag", "turn the follow camera about the helicopter (azimuth and elevation)");
  c.mouse("wheel", "camera distance");

  // Subparts: one +/- pair per movable part of the model, for each helicopter.
  struct PartKeys {
    const char* part;
    const char* plus;
    const char* minus;
    double step;
  };
  const PartKeys part_keys[] = {
      {"door", "o", "O", 15}, {"mast", "t", "T", 5}, {"rotor", "u", "U", 15}, {"tail_rotor", "i", "I", 15}};
  for (std::size_t p = 1; p < model_.parts.size(); ++p) {
    const helicopter::Part& part = model_.parts[p];
    if (!part.joint.movable()) continue;
    const PartKeys* keys = nullptr;
    for (const auto& pk : part_keys)
      if (part.name == pk.part) keys = &pk;
    const double step = keys ? keys->step : 10;
    for (const int sign : {1, -1}) {
      const std::string suffix = sign > 0 ? "+" : "-";
      const std::string what = "turn " + part.path + (part.joint.continuous ? " (spins)" : " (limited joint)");
      c.action(part.name + suffix, keys ? (sign > 0 ? keys->plus : keys->minus) : "", what + ", controlled helicopter",
               [this, p, step, sign] { scene_.move_part(controlled_, p, sign * step); });
      for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
        c.action(flight::FlightScene::helicopter_path(k) + "." + part.name + suffix, "",
                 what + ", helicopter " + std::to_string(k),
                 [this, p, step, sign, k] { scene_.move_part(k, p, sign * step); });
    }
  }
  c.action("rotors", "p", "start/stop the rotors of the controlled helicopter", [this] {
    auto& h = scene_.helicopters[static_cast<std::size_t>(controlled_)];
    h.rotors_spinning = !h.rotors_spinning;
  });
  for (int k = 0; k < flight::FlightScene::kHelicopters; ++k)
    c.action(flight::FlightScene::helicopter_path(k) + ".rotors", "",
             "start/stop helicopter " + std::to_string(k) + "'s rotors", [this, k] {
               auto& h = scene_.helicopters[static_cast<std::size_t>(k)];
               h.rotors_spinning = !h.rotors_spinning;
             });

  // Camera.
  const auto camera_step = [this](double flight::CameraState::*field, double step) {
    return [this, field, step] {
      scene_.camera.*field += step;
      scene_.camera.clamp();
    };
  };
  c.action("camera.azimuth+", "Right", "orbit the camera (azimuth +)",
           camera_step(&flight::CameraState::azimuth_deg, kAzimuthStep));
  c.action("camera.azimuth-", "Left", "orbit the camera (azimuth -)",
           camera_step(&flight::CameraState::azimuth_deg, -kAzimuthStep));
  c.action("camera.elevation+", "PageUp", "raise the camera",
           camera_step(&flight::CameraState::elevation_deg, kElevationStep));
  c.action("camera.elevation-", "PageDown", "lower the camera",
           camera_step(&flight::CameraState::elevation_deg, -kElevationStep));
  c.action("camera.distance+", "-", "move the camera away", camera_step(&flight::CameraState::distance, kDistanceStep));
  c.action("camera.distance-", "+", "move the camera closer",
           camera_step(&flight::CameraState::distance, -kDistanceStep));
  c.action("camera.follow", "c", "follow the other helicopter",
           [this] { scene_.camera.follows = (scene_.camera.follows + 1) % flight::FlightScene::kHelicopters; });

  // Light.
  const char* axis_names[3] = {"x", "y", "z"};
  for (std::size_t axis = 0; axis < 3; ++axis)
    for (const int sign : {1, -1}) {
      const std::string name = std::string("light.") + axis_names[axis] + (sign > 0 ? "+" : "-");
      const std::string key =
          sign > 0 ? std::string(1, static_cast<char>('x' + axis)) : std::string(1, static_cast<char>('X' + axis));
      c.action(name, key, std::string("move the light along world ") + axis_names[axis],
               [this, axis, sign] { scene_.light.position[axis] += sign * flight::LightState::kStep; });
    }
  c.action("light.ambient", "1", "switch the light's ambient term",
           [this] { scene_.light.ambient = !scene_.light.ambient; });
  c.action("light.diffuse", "2", "switch the light's diffuse term",
           [this] { scene_.light.diffuse = !scene_.light.diffuse; });
  c.action("light.specular", "3", "switch the light's specular term",
           [this] { scene_.light.specular = !scene_.light.specular; });
  c.action("reset", "r", "start poses, camera and light", [this] {
    scene_.reset();
    controlled_ = 0;
  });
  // Axes: b for the world and body axes, shift+b (B) for the finer level, every subpart's axes.
  c.action("axes.toggle", "b", "show or hide the world and helicopter body axes", [this] { show_axes_ = !show_axes_; });
  c.action("axes.parts.toggle", "B", "show or hide every subpart's local axes",
           [this] { show_part_axes_ = !show_part_axes_; });

  // Teaching views: each a parameter for --set and a key.
  c.boolean("view.stack", &show_stack_,
            "show the matrix stack of the last frame as a tree (push, pop, each transform and its matrix)");
  c.action("view.stack.toggle", "k", "show or hide the matrix-stack tree", [this] { show_stack_ = !show_stack_; });
  c.boolean("view.camera", &show_camera_,
            "show the follow camera's C = Rd*Re*Td and T, in both readings, beside the picture");
  c.action("view.camera.toggle", "f", "show or hide the follow camera's matrices",
           [this] { show_camera_ = !show_camera_; });
  c.choice("view.stencil", &stencil_view_, {"off", "corner", "full"},
           "show the stencil buffer as an image (0 nothing, 1 ground, 2 shadowed), in a corner or over the whole view");
  c.action("view.stencil.next", "v", "stencil-buffer view: off, corner, full",
           [this] { stencil_view_ = (stencil_view_ + 1) % 3; });
}

void FlightModel::update(double dt) {
  scene_.update(dt);
  sync_student();
}

bool FlightModel::animating() const {
  for (const auto& h : scene_.helicopters)
    if (h.rotors_spinning) return true;
  return false;
}

std::string FlightModel::status() const {
  char line[160];
  const Vec3d p = scene_.helicopters[static_cast<std::size_t>(controlled_)].pose.translation();
  std::snprintf(line, sizeof line, "flying heli%d at (%.1f, %.1f, %.1f), camera follows heli%d, %s per helicopter",
                controlled_, p.x, p.y, p.z, scene_.camera.follows,
                counted(model_.triangle_count(), "triangle").c_str());
  return line;
}

void FlightModel::drag_camera(double dx, double dy) {
  auto& cam = scene_.camera;
  orbit_by_drag(cam.azimuth_deg, cam.elevation_deg, dx, dy, flight::CameraState::kMaxElevation);
  cam.clamp();
}

void FlightModel::zoom_camera(double notches) {
  auto& cam = scene_.camera;
  cam.distance =
      zoom_by_scroll(cam.distance, notches, flight::CameraState::kMinDistance, flight::CameraState::kMaxDistance);
}

void FlightModel::inspect(JsonWriter& json) const {
  const auto& cam = scene_.camera;
  json.key("camera").begin_object();
  json.key("follows")
      .value(cam.follows)
      .key("azimuth_deg")
      .value(cam.azimuth_deg)
      .key("elevation_deg")
      .value(cam.elevation_deg);
  json.key("distance").value(cam.distance).key("chase").value(cam.chase);
  json.key("C").value(flight::camera_offset(cam));
  json.key("T").value(flight::camera_frame(cam, scene_.followed().pose));
  json.end_object();
}

void FlightModel::inspect_scene(JsonWriter& json) const {
  const auto& light = scene_.light;
  json.key("light").begin_object().key("position").value(light.position).key("ambient").value(light.ambient);
  json.key("diffuse").value(light.diffuse).key("specular").value(light.specular).end_object();
  json.key("helicopters").begin_array();
  for (const auto& h : scene_.helicopters) {
    json.begin_object()
        .key("pose")
        .value(h.pose)
        .key("rotors_spinning")
        .value(h.rotors_spinning)
        .key("parts")
        .begin_array();
    for (std::size_t p = 1; p < model_.parts.size(); ++p)
      json.begin_object()
          .key("path")
          .value(model_.parts[p].path)
          .key("angle_deg")
          .value(h.angles_deg[p])
          .key("attachment")
          .value(model_.parts[p].attachment)
          .key("axis")
          .value(model_.parts[p].joint.axis)
          .end_object();
    json.end_array().end_object();
  }
  json.end_array();
  json.key("ground_y").value(scene_.ground.y);
}

}  // namespace cglab
