// The scene a ray tracer renders (Assignment 4 Parts I and II, docs/reference.md, "Ray casting"):
// camera (glFrustum + gluLookAt), lights, Whitted materials, and the primitives — spheres, planes,
// triangles (flat or with per-vertex normals: NFF patches) and cones/cylinders (NFF `c`). Both the
// contract's scene files and NFF files are read into this one representation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/math/vec.h"

namespace cglab::raytrace {

struct Material {
  std::string name;
  Vec3d ka{}, kd{}, ks{};
  double shininess = 1;
  double reflect = 0;   // weight of the mirror ray
  double transmit = 0;  // weight of the refracted ray
  double ior = 1;
};

struct Light {
  Vec3d position{};
  Vec3d intensity{};
};

// glFrustum's l r b t n and gluLookAt's eye, center, up; the raster is width × height.
struct Camera {
  int width = 0, height = 0;
  double left = 0, right = 0, bottom = 0, top = 0, near = 0;
  Vec3d eye{0, 0, 0}, center{0, 0, -1}, up{0, 1, 0};
};

// Every primitive carries the 1-based object id (file order; NFF polygons split into several
// triangles keep one id) and its material index.
struct Sphere {
  Vec3d center;
  double radius;
  std::uint32_t object, material;
};

struct Plane {
  Vec3d normal;   // unit
  double offset;  // points p with normal·p = offset
  std::uint32_t object, material;
};

struct Triangle {
  Vec3d v[3];
  Vec3d n[3];  // per-vertex shading normals (unit); used only when smooth
  bool smooth = false;
  std::uint32_t object, material;
};

// NFF cone or cylinder: the open surface between the base disk (center, radius) and the apex disk.
struct Cone {
  Vec3d base;
  double base_radius;
  Vec3d apex;
  double apex_radius;
  std::uint32_t object, material;
};

struct Scene {
  std::string source;  // file name, for messages
  Camera camera;
  Vec3d background{0, 0, 0};
  Vec3d ambient{0, 0, 0};
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<Sphere> spheres;
  std::vector<Plane> planes;
  std::vector<Triangle> triangles;
  std::vector<Cone> cones;
  std::uint32_t object_count = 0;     // ids run 1 … object_count
  std::vector<std::string> warnings;  // "FILE:LINE: message", for the caller to print
};

}  // namespace cglab::raytrace
