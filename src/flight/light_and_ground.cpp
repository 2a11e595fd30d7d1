// See light_and_ground.h.
#include "flight/light_and_ground.h"

#include <cmath>

namespace cglab::flight {

namespace {
Vec4f rgba(bool on, const Vec3f& c) { return on ? Vec4f{c.x, c.y, c.z, 1.f} : Vec4f{0.f, 0.f, 0.f, 1.f}; }
}  // namespace

Vec4f LightState::ambient_rgba() const { return rgba(ambient, ambient_color); }
Vec4f LightState::diffuse_rgba() const { return rgba(diffuse, diffuse_color); }
Vec4f LightState::specular_rgba() const { return rgba(specular, specular_color); }

bool Ground::contains(const Vec3d& p) const { return std::abs(p.x) <= half_size && std::abs(p.z) <= half_size; }

Mat4d shadow_matrix(const LightState& light, const Ground& ground) {
  return planar_shadow(light.position, Vec3d{0, 1, 0}, ground.y);
}

}  // namespace cglab::flight
