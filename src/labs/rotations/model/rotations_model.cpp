// See rotations_model.h.
#include "labs/rotations/model/rotations_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/counted.h"
#include "core/math/orbit.h"
#include "core/rng.h"

namespace cglab {

using rotations::GlCall;

RotationsModel::RotationsModel(LabContext context) : LabModel(std::move(context)), fleet_(Vec2d{7.0, 6.0}) {
  declare_controls();
  if (!this->context().student_library.empty()) {
    student_ = std::make_unique<exercise::StudentLibrary>(exercise::StudentOptions{
        exercise::Lab::rotations, this->context().student_library, this->context().student_runner, 1024});
    controls_.choice("view", &view_, {"reference", "student", "difference"},
                     "with --student: the helicopters as cglab turns them, as the student's functions do, or the "
                     "student's with cglab's local axes beside each one that departs");
    sync_student();
  }
}

void RotationsModel::declare_controls() {
  for (const auto& input : rotations::all_inputs()) {
    const std::string name = input.name();
    // x/y/z turn positively, X/Y/Z (shifted) negatively.
    const std::string axis = name.substr(1);  // "X"
    const std::string key = input.sign > 0 ? std::string(1, "xyz"[static_cast<int>(input.axis)]) : axis;
    controls_.action(name, key,
                     "turn every helicopter 15 degrees " +
                         std::string(input.sign > 0 ? "counter-clockwise" : "clockwise") + " about " + axis +
                         " (looking down +" + axis + " toward the origin), each in its own way",
                     [this, input] {
                       turn_animation_.reset();
                       if (animate_turns_ && !offline_)
                         turn_animation_ = TurnAnimation{input,
                                                         fleet_.euler(),
                                                         fleet_.local_matrix().matrix(),
                                                         fleet_.world_matrix().matrix(),
                                                         fleet_.quaternion().quaternion(),
                                                         0.0};
                       turn(input);
                     });
  }
  controls_.action("reset", "r", "all four helicopters back to the identity orientation", [this] {
    turn_animation_.reset();
    fleet_.reset();
  });
  controls_.mouse("left-drag", "orbit the camera about the four helicopters");
  controls_.mouse("wheel", "move the camera closer or farther");
  controls_.mouse("right click", "the menu of the six rotations");
  controls_.action("gimbal", "g", "gimbal-lock demo: reset, then +Y six times (Euler Y = 90 deg); now try +X and +Z",
                   [this] { demonstrate_gimbal_lock(); });
  controls_.action("orthonormalize", "o", "re-orthonormalise the matrices and renormalise the quaternion now",
                   [this] { fleet_.repair(); });
  controls_.action("random1000", "n", "apply 1000 random inputs (watch the drift readout)",
                   [this] { apply_random_inputs(1000); });
  controls_.boolean("reorthonormalize", &reorthonormalize_,
                    "repair drift after every input (nearest rotation / renormalise)");
  controls_.boolean("local_axes", &local_axes_, "draw each helicopter's local axes");
  controls_.number("camera.azimuth", &azimuth_deg_, -180, 180,
                   "orbit angle about the world y axis (degrees); drag to change");
  controls_.number("camera.elevation", &elevation_deg_, -89, 89, "orbit height angle (degrees); drag to change");
  controls_.number("camera.distance", &distance_, 6, 120, "distance from the rectangle's centre; scroll to change")
      .with_log_scale();
  // Teaching views.
  controls_.boolean("view.stack", &show_stack_,
                    "show the matrix stack of the last frame as a tree (push, pop, each call and its matrix)");
  controls_.action("view.stack.toggle", "k", "show or hide the matrix-stack tree",
                   [this] { show_stack_ = !show_stack_; });
  controls_.boolean("animate", &animate_turns_,
                    "animate each 15 degree turn on screen (display only: the stored state takes the exact step at "
                    "once; off in headless shots)");
  controls_.action("animate.toggle", "m", "switch the turn animation on or off", [this] {
    animate_turns_ = !animate_turns_;
    turn_animation_.reset();
  });
}

void RotationsModel::turn(const rotations::RotationInput& input) {
  fleet_.apply(input);
  if (reorthonormalize_) fleet_.repair();
}

void RotationsModel::demonstrate_gimbal_lock() {
  turn_animation_.reset();
  fleet_.reset();
  for (int i = 0; i < 6; ++i) turn(*rotations::parse_input("+Y"));
}

void RotationsModel::apply_random_inputs(int count) {
  turn_animation_.reset();
  Rng rng(0x5eed0000u + random_batches_++);
  const auto& inputs = rotations::all_inputs();
  for (int i = 0; i < count; ++i) turn(inputs[static_cast<std::size_t>(rng.integer(0, 5))]);
}

void RotationsModel::update(double dt) {
  sync_student();
  if (!turn_animation_) return;
  turn_animation_->seconds += dt;
  if (turn_animation_->seconds >= kTurnSeconds) turn_animation_.reset();
}

void RotationsModel::set_offline(bool offline) {
  offline_ = offline;
  if (offline) turn_animation_.reset();
}

double RotationsModel::turn_fraction() const {
  if (!turn_animation_) return 1.0;
  const double t = std::clamp(turn_animation_->seconds / kTurnSeconds, 0.0, 1.0);
  return t * t * (3 - 2 * t);  // eases in and out
}

std::vector<GlCall> RotationsModel::display_calls(std::size_t i) const {
  if (student_ && view() != View::reference && student_gl_[i])
    return {rotations::GlCall::translate(fleet_.position(i)), rotations::GlCall::mult_matrix(*student_gl_[i])};
  if (!turn_animation_) return fleet_.modeling_calls(i);
  const TurnAnimation& a = *turn_animation_;
  const double f = turn_fraction();
  const Vec3d axis = rotations::axis_vector(a.input.axis);
  const double partial = f * a.input.radians();
  const Vec3d& position = fleet_.position(i);
  switch (i) {
    case 0: {  // Euler: the one stored angle moves by the fraction of its step
      rotations::EulerOrientation e = a.euler;
      Vec3d angles = e.angles_degrees();
      angles[static_cast<std::size_t>(a.input.axis)] += f * a.input.degrees();
      e.set_angles_degrees(angles);
      return e.modeling_calls(position);
    }
    case 1: {  // M·R(fθ): about the local axis
      rotations::LocalMatrixOrientation m;
      m.set_matrix(a.local * rotation_axis_angle(axis, partial));
      return m.modeling_calls(position);
    }
    case 2: {  // R(fθ)·M: about the world axis
      rotations::WorldMatrixOrientation m;
      m.set_matrix(rotation_axis_angle(axis, partial) * a.world);
      return m.modeling_calls(position);
    }
    default: {  // q·q(fθ)
      rotations::QuaternionOrientation q;
      q.set_quaternion(a.quaternion * Quatd::from_axis_angle(axis, partial));
      return q.modeling_calls(position);
    }
  }
}

Mat4d RotationsModel::view_matrix() const {
  const Vec3d centre = (fleet_.position(0) + fleet_.position(3)) * 0.5;
  const double az = radians(azimuth_deg_), el = radians(elevation_deg_);
  const Vec3d eye = centre + Vec3d{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance_;
  return look_at(eye, centre, Vec3d{0, 1, 0});
}

void RotationsModel::orbit(double dx, double dy) { orbit_by_drag(azimuth_deg_, elevation_deg_, dx, dy); }

void RotationsModel::zoom(double notches) { distance_ = zoom_by_scroll(distance_, notches, 6.0, 120.0); }

std::string RotationsModel::status() const {
  char line[128];
  std::snprintf(line, sizeof line, "%s, worst drift %.2e%s", counted(fleet_.history().size(), "input").c_str(),
                fleet_.worst_drift(), fleet_.euler().gimbal_locked() ? ", Euler helicopter in gimbal lock" : "");
  return line;
}

void RotationsModel::inspect(JsonWriter& json) const {
  json.key("inputs").begin_array();
  for (const auto& input : fleet_.history()) json.value(input.name());
  json.end_array();
}

void RotationsModel::stored_state(JsonWriter& json, std::size_t i) const {
  switch (i) {
    case 0:
      json.key("angles_deg").value(fleet_.euler().angles_degrees());
      break;
    case 1:
      json.key("matrix").value(fleet_.local_matrix().matrix());
      break;
    case 2:
      json.key("matrix").value(fleet_.world_matrix().matrix());
      break;
    case 3:
      json.key("quaternion").value(fleet_.quaternion().quaternion());
      break;
    default:
      break;
  }
  json.key("position").value(fleet_.position(i));
  json.key("drift").value(fleet_.orientation(i).drift());
}

}  // namespace cglab
