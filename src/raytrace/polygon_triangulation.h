// Triangulation of planar polygons, convex or concave (NFF `p` and `pp` entities: the SPD gears
// have 144-vertex concave faces), in the polygon's own plane: a fan for a convex polygon, ear
// clipping for the others, in O(n·r) for n vertices of which r are reflex.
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
// its vertices (the best an ear clipper can do). Degenerate (zero-area) polygons give none. A
// polygon whose ear clipping would take more than about 512 operations per vertex + 2·10^7 (a
// self-overlapping one, or a huge spiky one) throws cglab::Error instead, so none takes long.
std::vector<std::array<int, 3>> triangulate_polygon(std::span<const Vec3d> vertices);

}  // namespace cglab::raytrace
