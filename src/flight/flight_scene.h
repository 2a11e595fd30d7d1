// The whole flight scene of Assignment 3 — two helicopters, the follow camera, the light and the
// ground — and its scene graph: a small node structure where every edge carries exactly one
// transform (camera -> world: the viewing transform (T·C)⁻¹; world -> heliK: its pose;
// part -> subpart: attachment·R(joint)). The lab draws it by walking the graph with
// glPushMatrix / glMultMatrixf / glPopMatrix; paths are the dump's node paths (docs/reference.md).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "flight/follow_camera.h"
#include "flight/helicopter_state.h"
#include "flight/light_and_ground.h"
#include "geometry/mesh.h"
#include "helicopter/helicopter_model.h"

namespace cglab::flight {

struct SceneNode {
  std::string path;                   // "world", "heli0", "heli0/door", "heli0/mast/rotor"
  Mat4d edge;                         // parent frame -> this node's frame (the one transform of the edge)
  int helicopter = -1;                // -1 for the world
  std::size_t part = 0;               // model part index (0: the body)
  std::vector<std::size_t> children;  // indices into the node list
};

class FlightScene {
 public:
  static constexpr int kHelicopters = 2;

  explicit FlightScene(const helicopter::Model& model);  // the model must outlive the scene
  const helicopter::Model& model() const { return *model_; }

  std::array<HelicopterState, kHelicopters> helicopters;
  CameraState camera;
  LightState light;
  Ground ground;

  void reset();  // start poses, camera, light
  void update(double dt);
  // Every change of a helicopter goes through these three (the lab's actions and update()), and
  // each ends with keep_above_ground: flying into the ground stops at it.
  void fly(int k, void (HelicopterState::*motion)(double), double amount);
  void move_part(int k, std::size_t part, double degrees);
  // Lifts helicopter k straight up, where needed, until its lowest point is kGroundClearance above
  // the ground; no helicopter, model or pose, goes below ground.y (docs/reference.md, "Flight").
  void keep_above_ground(int k);
  static constexpr double kGroundClearance = 0.02;
  const HelicopterState& followed() const { return helicopters[static_cast<std::size_t>(camera.follows)]; }
  Mat4d view() const { return view_matrix(camera, followed().pose); }
  // nodes[0] is the world; each node's children come after it.
  std::vector<SceneNode> graph() const;
  static std::string helicopter_path(int k) { return "heli" + std::to_string(k); }
  // Highest world y of helicopter k's geometry (its parts' bounding boxes, posed): the planar
  // shadow from the light is whole only while the light is above all of it.
  double highest_point(int k) const { return height_range(k).second; }
  // Lowest world y of helicopter k's geometry, the same way (the boxes' corners: never above the
  // lowest vertex, so a clearance kept from it holds for every vertex).
  double lowest_point(int k) const { return height_range(k).first; }
  // Whether any of helicopter k can cast a ground shadow: the light is above the ground and above
  // its lowest point. Only the part below the light's height casts it (the view clips the
  // shadow pass there).
  bool casts_ground_shadow(int k) const { return light.position.y > lowest_point(k) && light.position.y > ground.y; }

 private:
  std::pair<double, double> height_range(int k) const;  // (lowest, highest) world y of the posed boxes
  const helicopter::Model* model_;
  std::vector<geometry::Bounds> part_bounds_;  // per part, in its own frame (computed once)
};

}  // namespace cglab::flight
