// See surfaces.h.
#include "geometry/surfaces.h"

#include <cmath>

namespace cglab::geometry {

namespace {

// sign(x)·|x|^p — the superquadric's signed power, so all octants come from one formula.
double signed_pow(double x, double p) {
  const double magnitude = std::pow(std::abs(x), p);
  return x < 0 ? -magnitude : magnitude;
}

Vertex make_vertex(const Vec3d& p, const Vec3d& n, double u, double v) {
  return {Vec3f(p), Vec3f(normalize(n)), {static_cast<float>(u), static_cast<float>(v)}, {1.f, 1.f, 1.f}};
}

// Adds triangle (a, b, c) wound so that its face normal agrees with the vertex normals.
void add_oriented_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const auto& va = mesh.vertices[a];
  const auto& vb = mesh.vertices[b];
  const auto& vc = mesh.vertices[c];
  const Vec3d face = cross(Vec3d(vb.position - va.position), Vec3d(vc.position - va.position));
  if (length_squared(face) < 1e-14) return;  // collapsed at a pole
  const Vec3d vertex_normals = Vec3d(va.normal + vb.normal + vc.normal);
  if (dot(face, vertex_normals) >= 0)
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  else
    mesh.indices.insert(mesh.indices.end(), {a, c, b});
}

// A flat quad p0 p1 p2 p3 (in order around its edge) with one normal.
void add_flat_quad(Mesh& mesh, const Vec3d (&p)[4], const Vec3d& normal) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) mesh.vertices.push_back(make_vertex(p[i], normal, uv[i][0], uv[i][1]));
  add_oriented_triangle(mesh, base, base + 1, base + 2);
  add_oriented_triangle(mesh, base, base + 2, base + 3);
}

}  // namespace

Mesh parametric_grid(int nu, int nv, const std::function<SurfacePoint(double u, double v)>& f) {
  Mesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>((nu + 1) * (nv + 1)));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = double(i) / nu, v = double(j) / nv;
      const SurfacePoint s = f(u, v);
      mesh.vertices.push_back(make_vertex(s.position, s.normal, u, v));
    }
  const auto index = [nu](int i, int j) { return static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      add_oriented_triangle(mesh, index(i, j), index(i + 1, j), index(i + 1, j + 1));
      add_oriented_triangle(mesh, index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  return mesh;
}

SurfacePoint superellipsoid_point(const SuperellipsoidShape& s, double u, double v) {
  const double omega = 2 * pi * u - pi;  // longitude around z
  const double eta = pi * v - pi / 2;    // latitude from the −z pole to the +z pole
  const double e1 = s.exponent_ns, e2 = s.exponent_ew;
  const double a = s.radii.x, b = s.radii.y, c = s.radii.z;
  const double ce = std::cos(eta), se = std::sin(eta), cw = std::cos(omega), sw = std::sin(omega);
  const Vec3d p{a * signed_pow(ce, e1) * signed_pow(cw, e2), b * signed_pow(ce, e1) * signed_pow(sw, e2),
                c * signed_pow(se, e1)};
  // Gradient of the implicit function, up to a positive factor (the "dual superquadric").
  Vec3d n{signed_pow(ce, 2 - e1) * signed_pow(cw, 2 - e2) / a, signed_pow(ce, 2 - e1) * signed_pow(sw, 2 - e2) / b,
          signed_pow(se, 2 - e1) / c};
  if (s.taper == 0) return {p, n};
  // Taper (x, y, z) ↦ (t x, t y, z), t = 1 − k z / c: normals transform by the inverse transpose
  // of its Jacobian [[t,0,x t'],[0,t,y t'],[0,0,1]], i.e. (nx/t, ny/t, nz − (x nx + y ny) t'/t).
  const double t = 1 - s.taper * p.z / c, dt = -s.taper / c;
  const Vec3d tapered{p.x * t, p.y * t, p.z};
  n = {n.x / t, n.y / t, n.z - (p.x * n.x + p.y * n.y) * dt / t};
  return {tapered, n};
}

Mesh superellipsoid(const SuperellipsoidShape& shape, int slices, int stacks) {
  return parametric_grid(slices, stacks, [&shape](double u, double v) { return superellipsoid_point(shape, u, v); });
}

Mesh sphere(double radius, int slices, int stacks) {
  return superellipsoid({{radius, radius, radius}, 1, 1, 0}, slices, stacks);
}

Mesh cylinder(double radius, double height, int slices) {
  Mesh mesh = parametric_grid(slices, 1, [radius, height](double u, double v) {
    const double theta = 2 * pi * u;
    const Vec3d radial{std::cos(theta), 0, -std::sin(theta)};
    return SurfacePoint{radial * radius + Vec3d{0, v * height, 0}, radial};
  });
  for (const double y : {0.0, height}) {
    const Vec3d normal{0, y > 0 ? 1.0 : -1.0, 0};
    const auto center = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(make_vertex({0, y, 0}, normal, 0.5, 0.5));
    for (int i = 0; i <= slices; ++i) {
      const double theta = 2 * pi * i / slices;
      mesh.vertices.push_back(make_vertex({radius * std::cos(theta), y, -radius * std::sin(theta)}, normal,
                                          0.5 + 0.5 * std::cos(theta), 0.5 + 0.5 * std::sin(theta)));
    }
    for (int i = 0; i < slices; ++i)
      add_oriented_triangle(mesh, center, center + 1 + static_cast<std::uint32_t>(i),
                            center + 2 + static_cast<std::uint32_t>(i));
  }
  return mesh;
}

Mesh box(const Vec3d& size) {
  Mesh mesh;
  const Vec3d h = size * 0.5;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      Vec3d normal;
      normal[static_cast<std::size_t>(axis)] = side;
      Vec3d corners[4];
      const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k = 0; k < 4; ++k) {
        corners[k][static_cast<std::size_t>(axis)] = side * h[static_cast<std::size_t>(axis)];
        corners[k][static_cast<std::size_t>(a1)] = signs[k][0] * h[static_cast<std::size_t>(a1)];
        corners[k][static_cast<std::size_t>(a2)] = signs[k][1] * h[static_cast<std::size_t>(a2)];
      }
      add_flat_quad(mesh, corners, normal);
    }
  return mesh;
}

}  // namespace cglab::geometry
