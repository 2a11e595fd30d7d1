// Surface generators written by us from analytic models (Assignment 3 Part II: "an algorithm
// written entirely by you for generating surfaces from an analytical model"). Every generator sets
// positions, unit normals from the analytic derivative (never by averaging faces, never per frame)
// and texture coordinates; colors start white (paint them with mesh.h's helpers).
//
//   superellipsoid  |x/a|^(2/e2)+|y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) = 1, polar axis z, optionally
//                   tapered along z (x, y scaled by 1 − taper·z/c): the fuselage, canopy, tail boom,
//                   rotor hub, light sphere. Normals: the superquadric's dual formula, carried
//                   through the taper by the inverse-transpose Jacobian.
//   cylinder        closed: smooth side (radial normals) and two flat caps (axis normals).
//   box             six flat faces with face normals: door, blades, fins, struts.
#pragma once

#include <functional>

#include "geometry/mesh.h"

namespace cglab::geometry {

// A point of a parametric surface with its (not necessarily unit) normal.
struct SurfacePoint {
  Vec3d position;
  Vec3d normal;
};

// Tessellates f over (u, v) ∈ [0,1]² into nu × nv quads (two triangles each), texture coordinate
// (u, v). Triangles are wound counter-clockwise as seen from the side the normals point to;
// triangles that collapse at a pole are dropped.
Mesh parametric_grid(int nu, int nv, const std::function<SurfacePoint(double u, double v)>& f);

struct SuperellipsoidShape {
  Vec3d radii{1, 1, 1};    // a (x), b (y), c (z: the polar axis)
  double exponent_ns = 1;  // e1: between the poles (1 round, < 1 boxier, > 1 pinched)
  double exponent_ew = 1;  // e2: around the polar axis
  double taper = 0;        // |taper| < 1: cross-section scaled by 1 − taper·z/c (nose end fatter)
};
// The analytic surface point at longitude u and latitude v (both in [0,1]).
SurfacePoint superellipsoid_point(const SuperellipsoidShape& shape, double u, double v);
Mesh superellipsoid(const SuperellipsoidShape& shape, int slices, int stacks);
Mesh sphere(double radius, int slices, int stacks);

// Closed cylinder of the given radius along +y from y = 0 to y = height.
Mesh cylinder(double radius, double height, int slices);
// Axis-aligned closed box centred at the origin.
Mesh box(const Vec3d& size);

}  // namespace cglab::geometry
