// Triangle meshes as the labs draw them: per-vertex position, unit normal, texture coordinate and
// color, plus the material and texture a surface is lit and colored with. Plain data, no GL: the
// helicopter model (Assignments 2 and 3) is built from these and gl/mesh.h uploads them.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math/mat.h"

namespace cglab::geometry {

struct Vertex {
  Vec3f position;
  Vec3f normal;  // unit length, precomputed once (Assignment 3: no per-frame normals, no GL_NORMALIZE)
  Vec2f uv;      // texture coordinate
  Vec3f color;   // used where lighting is off (Lab 2); lit drawing uses the surface's Material
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// glMaterialfv parameters (RGBA as OpenGL takes them).
struct Material {
  Vec4f ambient{0.2f, 0.2f, 0.2f, 1.f};
  Vec4f diffuse{0.8f, 0.8f, 0.8f, 1.f};
  Vec4f specular{0.f, 0.f, 0.f, 1.f};
  Vec4f emission{0.f, 0.f, 0.f, 1.f};
  float shininess = 0.f;  // 0 … 128
};

// Ambient = diffuse·ambient_fraction, with a white specular highlight of the given strength.
Material make_material(Vec3f color, float specular, float shininess, float ambient_fraction = 0.35f);

// Which image a surface is textured with (the labs own the images; the model only names the slot).
enum class TextureSlot { None, Fuselage };

// One drawable piece: a mesh with its material and optional texture.
struct Surface {
  const char* name = "";  // "fuselage", "canopy" … for panels and tests
  Mesh mesh;
  Material material;
  TextureSlot texture = TextureSlot::None;
};

// Appends `b` to `a` (indices shifted).
void append(Mesh& a, const Mesh& b);
// Applies the affine transform m to positions and its inverse transpose to normals (renormalised),
// reversing triangle winding if m mirrors. Done once at model-building time, never per frame.
Mesh transformed(const Mesh& mesh, const Mat4d& m);
// Sets every vertex color.
Mesh colored(Mesh mesh, Vec3f color);

// Axis-aligned bounds of the positions (min, max); zero mesh gives zeros.
struct Bounds {
  Vec3f min, max;
};
Bounds bounds(const Mesh& mesh);

}  // namespace cglab::geometry
