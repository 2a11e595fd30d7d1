// Ear clipping (see polygon_triangulation.h). The polygon is projected onto the coordinate plane
// its normal is most aligned with, made counter-clockwise, and ears are cut: a convex vertex whose
// triangle contains no other vertex. O(n²) per polygon, fine for NFF's polygon sizes.
#include "raytrace/polygon_triangulation.h"

#include <cmath>

namespace cglab::raytrace {

Vec3d newell_normal(std::span<const Vec3d> v) {
  Vec3d n{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3d& a = v[i];
    const Vec3d& b = v[(i + 1) % v.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

namespace {

double orient(const Vec2d& a, const Vec2d& b, const Vec2d& c) { return cross(b - a, c - a); }

// Closed triangle test for a counter-clockwise triangle abc.
bool inside_or_on(const Vec2d& p, const Vec2d& a, const Vec2d& b, const Vec2d& c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(std::span<const Vec3d> vertices) {
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return out;
  const Vec3d normal = newell_normal(vertices);
  if (!(length_squared(normal) > 0)) return out;
  if (n == 3) return {{0, 1, 2}};

  // Project by dropping the dominant axis, keeping the orientation so that the polygon's own
  // winding (counter-clockwise about its normal) stays counter-clockwise in 2D.
  const Vec3d an{std::abs(normal.x), std::abs(normal.y), std::abs(normal.z)};
  const int drop = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
  const int u = (drop + 1) % 3, w = (drop + 2) % 3;
  const bool flip = normal[static_cast<std::size_t>(drop)] < 0;
  std::vector<Vec2d> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3d& q = vertices[static_cast<std::size_t>(i)];
    p[static_cast<std::size_t>(i)] = {q[static_cast<std::size_t>(u)], flip ? -q[static_cast<std::size_t>(w)] : q[static_cast<std::size_t>(w)]};
  }

  // Remaining polygon as a list of vertex indices, without consecutive duplicates.
  std::vector<int> ring;
  for (int i = 0; i < n; ++i)
    if (ring.empty() || !(p[static_cast<std::size_t>(ring.back())] == p[static_cast<std::size_t>(i)])) ring.push_back(i);
  while (ring.size() > 1 && p[static_cast<std::size_t>(ring.front())] == p[static_cast<std::size_t>(ring.back())]) ring.pop_back();

  auto P = [&](int index) -> const Vec2d& { return p[static_cast<std::size_t>(index)]; };
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    int ear = -1;
    for (int k = 0; k < m && ear < 0; ++k) {
      const int a = ring[static_cast<std::size_t>((k + m - 1) % m)], b = ring[static_cast<std::size_t>(k)],
                c = ring[static_cast<std::size_t>((k + 1) % m)];
      const double o = orient(P(a), P(b), P(c));
      if (o < 0) continue;  // reflex
      if (o == 0) {         // collinear: drop the middle vertex without emitting a triangle
        ear = k;
        break;
      }
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        const int q = ring[static_cast<std::size_t>(j)];
        if (q == a || q == b || q == c) continue;
        if (P(q) == P(a) || P(q) == P(b) || P(q) == P(c)) continue;
        if (inside_or_on(P(q), P(a), P(b), P(c))) empty = false;
      }
      if (empty) ear = k;
    }
    // No ear (self-intersecting input or rounding): cut the most convex vertex so that the loop
    // always terminates with a cover of the vertices.
    if (ear < 0) {
      double best = -INFINITY;
      for (int k = 0; k < m; ++k) {
        const double o = orient(P(ring[static_cast<std::size_t>((k + m - 1) % m)]), P(ring[static_cast<std::size_t>(k)]),
                                P(ring[static_cast<std::size_t>((k + 1) % m)]));
        if (o > best) best = o, ear = k;
      }
    }
    const int a = ring[static_cast<std::size_t>((ear + m - 1) % m)], b = ring[static_cast<std::size_t>(ear)],
              c = ring[static_cast<std::size_t>((ear + 1) % m)];
    if (orient(P(a), P(b), P(c)) > 0) out.push_back({a, b, c});
    ring.erase(ring.begin() + ear);
  }
  if (ring.size() == 3 && orient(P(ring[0]), P(ring[1]), P(ring[2])) > 0) out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

}  // namespace cglab::raytrace
