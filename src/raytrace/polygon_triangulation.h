// Triangulation of planar polygons, convex or concave (NFF `p` and `pp` entities: the SPD gears
// have 144-vertex concave faces), by ear clipping in the polygon's own plane.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/math/vec.h"

namespace cglab::raytrace {

// Newell's normal: robust for any simple polygon, its length is twice the area (zero: degenerate).
Vec3d newell_normal(std::span<const Vec3d> vertices);

// Triangles (indices into vertices) covering the polygon, each wound like the polygon. Polygons
// with repeated or collinear vertices are handled; a self-intersecting one still gets a cover of
// its vertices (the best an ear clipper can do). Degenerate (zero-area) polygons give none.
std::vector<std::array<int, 3>> triangulate_polygon(std::span<const Vec3d> vertices);

}  // namespace cglab::raytrace
