// SPD "gears", written by us from Eric Haines' description in the Standard Procedural
// Databases (SPD 3.14, public domain): size³ meshed gears in a cube above a reflective square, five
// lights. Each gear is a 144-vertex concave face on top and bottom (36 teeth × 4 points) joined by
// 144 side rectangles; every fifth gear (by grid position) is a transmitter. The constants and
// the order of the arithmetic follow SPD's generator so the default size prints as SPD's own
// gears.nff does, number for number.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "spd/generators.h"

namespace cglab::spd {
namespace {

constexpr int teeth = 36;  // SPD requires a multiple of 4
// Teeth stop a little short of the full radius so meshing gears never share a surface.
constexpr double outer_edge_ratio = 0.995;
constexpr double inner_edge_ratio = 0.9;
constexpr double edge_difference = 1.0 - inner_edge_ratio;
constexpr double depth_ratio = 0.1;  // gear thickness relative to its width, at most

// The rotation about z as SPD applies it (row vector times its rotation matrix), written term by
// term in that order so every product and sum rounds exactly as SPD's did.
Vec3d rotate_about_z(const Vec3d& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {p.x * c + p.y * -s + p.z * 0.0, p.x * s + p.y * c + p.z * 0.0, p.x * 0.0 + p.y * 0.0 + p.z * 1.0};
}

// One tooth's four outline points: two on the tip circle (±0.19 of the tooth pitch), two on the
// root circle (0.3 and 0.7 of the pitch).
void append_tooth(std::vector<Vec3d>& outline, double gear_angle, double tooth_angle, const Vec3d& center,
                  const Vec3d& tip, const Vec3d& root) {
  outline.push_back(rotate_about_z(tip, gear_angle - 0.19 * tooth_angle) + center);
  outline.push_back(rotate_about_z(tip, gear_angle + 0.19 * tooth_angle) + center);
  outline.push_back(rotate_about_z(root, gear_angle + 0.3 * tooth_angle) + center);
  outline.push_back(rotate_about_z(root, gear_angle + 0.7 * tooth_angle) + center);
}

// The outline of one face; the bottom runs the other way round so both faces point outward.
std::vector<Vec3d> face_outline(const Vec3d& center, double offset_angle, double tip_radius, double root_radius,
                                double z, double direction) {
  const double tooth_angle = 2.0 * pi / static_cast<double>(teeth);
  std::vector<Vec3d> outline;
  outline.reserve(4 * teeth);
  for (int tooth = 0; tooth < teeth; ++tooth) {
    const double step = 2.0 * pi * static_cast<double>(tooth) / static_cast<double>(teeth);
    const double gear_angle = direction > 0 ? offset_angle + step : offset_angle - step;
    append_tooth(outline, gear_angle, direction * tooth_angle, center, {tip_radius, 0.0, z}, {root_radius, 0.0, z});
  }
  return outline;
}

void write_gear(NffWriter& out, const Vec3d& center, double offset_angle, double tip_radius, double root_radius,
                double thickness) {
  const std::vector<Vec3d> top = face_outline(center, offset_angle, tip_radius, root_radius, 0.0, +1.0);
  out.polygon(top);
  for (std::size_t side = 0; side < top.size(); ++side) {
    const Vec3d& a = top[side];
    const Vec3d& b = top[(side + 1) % top.size()];
    const std::array<Vec3d, 4> rectangle = {a, Vec3d{a.x, a.y, a.z - thickness}, Vec3d{b.x, b.y, b.z - thickness}, b};
    out.polygon(rectangle);
  }
  out.polygon(face_outline(center, offset_angle, tip_radius, root_radius, -thickness, -1.0));
}

double fraction(double value) { return value - static_cast<int>(value); }

// SPD's pseudo-random gear colour, scaled so its largest component is 1.
Vec3d gear_color(int ix, int iy, int iz) {
  Vec3d c{0.01 + fraction(static_cast<double>(ix * 3 + iy * 2 + iz + 1) * 5.0 / 7.0),
          0.01 + fraction(static_cast<double>(iy * 3 + iz * 2 + ix + 1) * 3.0 / 7.0),
          0.01 + fraction(static_cast<double>(iz * 3 + ix * 2 + iy + 1) * 2.0 / 7.0)};
  double scale = c.x > c.y ? c.x : c.y;
  scale = scale > c.z ? scale : c.z;
  return {c.x / scale, c.y / scale, c.z / scale};
}

}  // namespace

void write_gears(NffWriter& out, int size) {
  if (size < 1) throw Error("spd gears: the size must be at least 1, not " + std::to_string(size));
  out.background({0.078, 0.361, 0.753});
  out.view({-1.1, -2.1, 2.6}, {0, 0, 0}, {0, 0, 1}, 45.0, 1.0, 512, 512);
  out.light({2.0, 4.0, 4.0});
  out.light({-2.0, 4.0, 3.0});
  out.light({2.0, -2.5, 2.5});
  out.light({-1.0, -4.0, 2.0});
  out.light({-1.111, -2.121, 2.626});  // just behind the eye

  Surface ground;
  ground.color = {1.0, 0.85, 0.7};
  ground.kd = 0.3;
  ground.ks = 0.6;
  ground.shine = phong_exponent(37.0);
  ground.ior = 0.0;  // SPD writes 0 for the index of opaque surfaces
  out.surface(ground);
  const std::array<Vec3d, 4> square = {Vec3d{2, 2, 0}, Vec3d{-2, 2, 0}, Vec3d{-2, -2, 0}, Vec3d{2, -2, 0}};
  out.polygon(square);

  const double n = static_cast<double>(size);
  const double outer_radius = 1.0 / (n - static_cast<double>(size - 1) * edge_difference / 2.0);
  const Vec3d first_center{-1.0 + outer_radius, -1.0 + outer_radius, 1.0};
  const Vec3d spacing{outer_radius * (2.0 - edge_difference), outer_radius * (2.0 - edge_difference), -1.0 / n};
  const double thickness = depth_ratio < 1.0 / (2.0 * n) ? depth_ratio : 1.0 / (2.0 * n);

  for (int iz = 0; iz < size; ++iz) {
    for (int iy = 0; iy < size; ++iy) {
      for (int ix = 0; ix < size; ++ix) {
        const Vec3d center{first_center.x + static_cast<double>(ix) * spacing.x,
                           first_center.y + static_cast<double>(iy) * spacing.y,
                           first_center.z + static_cast<double>(iz) * spacing.z};
        Surface gear;
        gear.color = gear_color(ix, iy, iz);
        gear.ks = 0.0;
        gear.shine = phong_exponent(0.0);
        gear.ior = 0.0;
        if ((ix * 4 + iy * 2 + iz) % 5 == 0) {
          gear.kd = 0.2;
          gear.transmittance = 0.8;
          gear.ior = 1.1;
        } else {
          gear.kd = 1.0;
        }
        out.surface(gear);
        // Neighbouring gears are turned by half a tooth so their teeth interlock.
        const double angle = pi * static_cast<double>((ix + iy + iz) % 2) / static_cast<double>(teeth);
        write_gear(out, center, angle, outer_edge_ratio * outer_radius, (1.0 - edge_difference) * outer_radius,
                   thickness);
      }
    }
  }
}

}  // namespace cglab::spd
