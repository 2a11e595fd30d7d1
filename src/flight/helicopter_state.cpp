// See helicopter_state.h.
#include "flight/helicopter_state.h"

namespace cglab::flight {

HelicopterState::HelicopterState(const helicopter::Model& model, const Mat4d& start_pose)
    : pose(start_pose), angles_deg(model.rest_angles()) {}

void HelicopterState::pitch(double degrees) { pose = orthonormalized(pose * rotation_x(radians(degrees))); }
void HelicopterState::yaw(double degrees) { pose = orthonormalized(pose * rotation_y(radians(degrees))); }
void HelicopterState::roll(double degrees) { pose = orthonormalized(pose * rotation_z(radians(degrees))); }
void HelicopterState::forward(double distance) { pose = pose * translation(Vec3d{0, 0, -distance}); }

void HelicopterState::move_part(const helicopter::Model& model, std::size_t part, double degrees) {
  angles_deg.at(part) = model.parts.at(part).joint.limit(angles_deg[part] + degrees);
}

void HelicopterState::update(const helicopter::Model& model, double dt) {
  if (!rotors_spinning) return;
  const std::size_t main_rotor = model.find("rotor"), tail_rotor = model.find("tail_rotor");
  if (main_rotor < model.parts.size()) move_part(model, main_rotor, rotor_speed_dps * dt);
  if (tail_rotor < model.parts.size()) move_part(model, tail_rotor, 3 * rotor_speed_dps * dt);
}

Mat4d orthonormalized(const Mat4d& pose) {
  const Mat3d l = pose.linear();
  const Vec3d x = normalize(l.column(0));
  const Vec3d y = normalize(l.column(1) - x * dot(x, l.column(1)));
  const Vec3d z = cross(x, y);
  Mat3d r;
  r.set_column(0, x);
  r.set_column(1, y);
  r.set_column(2, z);
  Mat4d out = Mat4d::from_linear(r);
  out.set_translation(pose.translation());
  return out;
}

}  // namespace cglab::flight
