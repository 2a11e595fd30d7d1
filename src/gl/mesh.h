// Meshes on the GPU: plain mesh data (geometry/mesh.h) compiled once into display lists (vertex
// arrays captured by glDrawElements at compile time), and materials through glMaterialfv. Generic:
// the walk of the helicopter model's part hierarchy is labs/model_drawing.h's. Geometry is never
// rebuilt per frame.
#pragma once

#include <cstddef>

#include "geometry/mesh.h"
#include "gl/gl.h"

namespace cglab::gl {

// Two display lists of one mesh: `full` sends normals, texture coordinates and colors with the
// positions; `bare` only positions (shadow and stencil passes, where a constant color is wanted).
struct MeshHandle {
  GLuint full = 0;
  GLuint bare = 0;
  std::size_t triangles = 0;
};

MeshHandle upload(const geometry::Mesh& mesh);
void draw(const MeshHandle& mesh);
void draw_bare(const MeshHandle& mesh);
void release(MeshHandle& mesh);

// glMaterialfv(GL_FRONT_AND_BACK, …) for ambient, diffuse, specular, emission and shininess.
void apply_material(const geometry::Material& material);

}  // namespace cglab::gl
