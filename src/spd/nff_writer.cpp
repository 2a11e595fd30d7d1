// NFF statements in SPD's own spelling (%g numbers, one statement per line).
#include "spd/nff_writer.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"

namespace cglab::spd {

double phong_exponent(double highlight_half_angle_degrees) {
  // Written as SPD evaluates it (pi * degrees / 180), so the exponents print as in SPD's files.
  const double angle = pi * highlight_half_angle_degrees / 180.0;
  if (angle <= 0.0) return 100000.0;
  if (angle >= pi / 2.0) return 1.0;
  return std::log(0.5) / std::log(std::cos(angle));
}

void NffWriter::numbers(std::span<const double> values) {
  char buffer[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%g", values[i]);
    if (i > 0) out_ << ' ';
    out_ << buffer;
  }
  out_ << '\n';
}

void NffWriter::background(const Vec3d& c) {
  out_ << "b ";
  numbers(std::vector<double>{c.x, c.y, c.z});
}

void NffWriter::view(const Vec3d& from, const Vec3d& at, const Vec3d& up, double angle_deg, double hither, int width,
                     int height) {
  out_ << "v\nfrom ";
  numbers(std::vector<double>{from.x, from.y, from.z});
  out_ << "at ";
  numbers(std::vector<double>{at.x, at.y, at.z});
  out_ << "up ";
  numbers(std::vector<double>{up.x, up.y, up.z});
  out_ << "angle ";
  numbers(std::vector<double>{angle_deg});
  out_ << "hither ";
  numbers(std::vector<double>{hither});
  out_ << "resolution " << width << ' ' << height << '\n';
}

void NffWriter::light(const Vec3d& p) {
  out_ << "l ";
  numbers(std::vector<double>{p.x, p.y, p.z});
}

void NffWriter::surface(const Surface& s) {
  out_ << "f ";
  numbers(std::vector<double>{s.color.x, s.color.y, s.color.z, s.kd, s.ks, s.shine, s.transmittance, s.ior});
}

void NffWriter::sphere(const Vec3d& c, double r) {
  out_ << "s ";
  numbers(std::vector<double>{c.x, c.y, c.z, r});
}

void NffWriter::cone(const Vec3d& b, double br, const Vec3d& a, double ar) {
  out_ << "c ";
  numbers(std::vector<double>{b.x, b.y, b.z, br, a.x, a.y, a.z, ar});
}

void NffWriter::polygon(std::span<const Vec3d> vertices) {
  out_ << "p " << vertices.size() << '\n';
  for (const Vec3d& v : vertices) numbers(std::vector<double>{v.x, v.y, v.z});
}

void NffWriter::polygon_with_normals(std::span<const Vec3d> vertices, std::span<const Vec3d> normals) {
  if (vertices.size() != normals.size()) throw Error("NFF writer: a pp polygon needs one normal per vertex");
  out_ << "pp " << vertices.size() << '\n';
  for (std::size_t i = 0; i < vertices.size(); ++i)
    numbers(std::vector<double>{vertices[i].x, vertices[i].y, vertices[i].z, normals[i].x, normals[i].y, normals[i].z});
}

}  // namespace cglab::spd
