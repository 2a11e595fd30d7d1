// NFF output as Eric Haines' Standard Procedural Databases write it (SPD-NFF.TXT): one statement
// per call, numbers in C's %g (six significant digits), so a generated scene reads like SPD's own
// files line for line. Used by every generator in spd/.
#pragma once

#include <ostream>
#include <span>

#include "core/math/vec.h"

namespace cglab::spd {

struct Surface {
  Vec3d color{1, 1, 1};
  double kd = 1, ks = 0, shine = 0, transmittance = 0, ior = 1;
};

// SPD describes a highlight by the half angle (degrees) at which it falls to 50 %; NFF wants the
// Phong exponent. SPD's own conversion: log(0.5) / log(cos(angle)), 100000 for angle <= 0 (no
// visible highlight), 1 for angle >= 90 degrees.
double phong_exponent(double highlight_half_angle_degrees);

class NffWriter {
 public:
  explicit NffWriter(std::ostream& out) : out_(out) {}

  // "b R G B"
  void background(const Vec3d& color);
  // "v", "from", "at", "up", "angle", "hither", "resolution" lines.
  void view(const Vec3d& from, const Vec3d& at, const Vec3d& up, double angle_deg, double hither, int width,
            int height);
  // "l X Y Z"
  void light(const Vec3d& position);
  // "f R G B Kd Ks Shine T ior"
  void surface(const Surface& s);
  // "s X Y Z R"
  void sphere(const Vec3d& center, double radius);
  // "c BX BY BZ BR AX AY AZ AR" (one line, as SPD's files have it)
  void cone(const Vec3d& base, double base_radius, const Vec3d& apex, double apex_radius);
  // "p N" then N vertex lines.
  void polygon(std::span<const Vec3d> vertices);
  // "pp N" then N "X Y Z NX NY NZ" lines.
  void polygon_with_normals(std::span<const Vec3d> vertices, std::span<const Vec3d> normals);

  std::ostream& stream() { return out_; }

 private:
  void numbers(std::span<const double> values);
  std::ostream& out_;
};

}  // namespace cglab::spd
