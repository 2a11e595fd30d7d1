// See flight_scene.h.
#include "flight/flight_scene.h"

#include <algorithm>
#include <limits>

namespace cglab::flight {

namespace {
// Start poses: side by side above the ground, the second one turned a little toward the first.
Mat4d start_pose(int k) {
  return k == 0 ? translation(Vec3d{-2.5, 2.6, 0.5}) : translation(Vec3d{3.5, 3.2, -3.0}) * rotation_y(radians(25.0));
}
}  // namespace

FlightScene::FlightScene(const helicopter::Model& model) : model_(&model) {
  for (const auto& part : model.parts) {
    geometry::Mesh all;
    for (const auto& s : part.surfaces) geometry::append(all, s.mesh);
    part_bounds_.push_back(geometry::bounds(all));
  }
  reset();
}

std::pair<double, double> FlightScene::height_range(int k) const {
  const HelicopterState& h = helicopters[static_cast<std::size_t>(k)];
  double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
  for (std::size_t i = 0; i < model_->parts.size(); ++i) {
    const Mat4d to_world = h.pose * model_->part_to_body(i, h.angles_deg);
    const geometry::Bounds& b = part_bounds_[i];
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3d p{corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y, corner & 4 ? b.max.z : b.min.z};
      const double y = transform_point(to_world, p).y;
      bottom = std::min(bottom, y);
      top = std::max(top, y);
    }
  }
  return {bottom, top};
}

void FlightScene::keep_above_ground(int k) {
  HelicopterState& h = helicopters[static_cast<std::size_t>(k)];
  const double lift = ground.y + kGroundClearance - lowest_point(k);
  if (lift > 0) h.pose = translation(Vec3d{0, lift, 0}) * h.pose;
}

void FlightScene::fly(int k, void (HelicopterState::*motion)(double), double amount) {
  (helicopters[static_cast<std::size_t>(k)].*motion)(amount);
  keep_above_ground(k);
}

void FlightScene::move_part(int k, std::size_t part, double degrees) {
  helicopters[static_cast<std::size_t>(k)].move_part(*model_, part, degrees);
  keep_above_ground(k);
}

void FlightScene::reset() {
  for (int k = 0; k < kHelicopters; ++k)
    helicopters[static_cast<std::size_t>(k)] = HelicopterState(*model_, start_pose(k));
  camera = CameraState{};
  light = LightState{};
}

void FlightScene::update(double dt) {
  for (int k = 0; k < kHelicopters; ++k) {
    helicopters[static_cast<std::size_t>(k)].update(*model_, dt);  // spinning rotors reach lower, too
    keep_above_ground(k);
  }
}

std::vector<SceneNode> FlightScene::graph() const {
  std::vector<SceneNode> nodes;
  nodes.push_back({"world", view(), -1, 0, {}});
  for (int k = 0; k < kHelicopters; ++k) {
    const HelicopterState& h = helicopters[static_cast<std::size_t>(k)];
    const std::size_t first = nodes.size();  // this helicopter's body node; part i is node first + i
    for (std::size_t i = 0; i < model_->parts.size(); ++i) {
      const helicopter::Part& part = model_->parts[i];
      const std::string path = part.parent < 0 ? helicopter_path(k) : helicopter_path(k) + "/" + part.path;
      const Mat4d edge = part.parent < 0 ? h.pose : model_->edge_transform(i, h.angles_deg[i]);
      const std::size_t parent = part.parent < 0 ? 0 : first + static_cast<std::size_t>(part.parent);
      nodes[parent].children.push_back(nodes.size());
      nodes.push_back({path, edge, k, i, {}});
    }
  }
  return nodes;
}

}  // namespace cglab::flight
