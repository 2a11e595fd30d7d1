// See mesh.h.
#include "geometry/mesh.h"

#include <algorithm>

namespace cglab::geometry {

Material make_material(Vec3f color, float specular, float shininess, float ambient_fraction) {
  Material m;
  m.diffuse = {color.x, color.y, color.z, 1.f};
  m.ambient = {color.x * ambient_fraction, color.y * ambient_fraction, color.z * ambient_fraction, 1.f};
  m.specular = {specular, specular, specular, 1.f};
  m.shininess = shininess;
  return m;
}

void append(Mesh& a, const Mesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  a.indices.reserve(a.indices.size() + b.indices.size());
  for (const auto i : b.indices) a.indices.push_back(base + i);
}

Mesh transformed(const Mesh& mesh, const Mat4d& m) {
  const Mat3d linear = m.linear();
  const Mat3d normal_matrix = transpose(inverse(linear));
  Mesh out = mesh;
  for (auto& v : out.vertices) {
    v.position = Vec3f(transform_point(m, Vec3d(v.position)));
    v.normal = Vec3f(normalize(normal_matrix * Vec3d(v.normal)));
  }
  if (determinant(linear) < 0)
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) std::swap(out.indices[t + 1], out.indices[t + 2]);
  return out;
}

Mesh colored(Mesh mesh, Vec3f color) {
  for (auto& v : mesh.vertices) v.color = color;
  return mesh;
}

Bounds bounds(const Mesh& mesh) {
  if (mesh.vertices.empty()) return {};
  Bounds b{mesh.vertices[0].position, mesh.vertices[0].position};
  for (const auto& v : mesh.vertices) {
    b.min = min(b.min, v.position);
    b.max = max(b.max, v.position);
  }
  return b;
}

}  // namespace cglab::geometry
