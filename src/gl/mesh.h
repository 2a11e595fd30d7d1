// Meshes on the GPU: helicopter::Mesh compiled once into display lists (vertex arrays captured by
// glDrawElements at compile time), materials through glMaterialfv, and the whole helicopter model
// drawn as a glPushMatrix/glMultMatrixf/glPopMatrix walk of its part hierarchy. Shared by Lab 2
// (rotations) and Lab 3 (flight); geometry is never rebuilt per frame.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "gl/gl.h"
#include "helicopter/helicopter_model.h"

namespace cglab::gl {

// Two display lists of one mesh: `full` sends normals, texture coordinates and colors with the
// positions; `bare` only positions (shadow and stencil passes, where a constant color is wanted).
struct MeshHandle {
  GLuint full = 0;
  GLuint bare = 0;
  std::size_t triangles = 0;
};

MeshHandle upload(const helicopter::Mesh& mesh);
void draw(const MeshHandle& mesh);
void draw_bare(const MeshHandle& mesh);
void release(MeshHandle& mesh);

// glMaterialfv(GL_FRONT_AND_BACK, …) for ambient, diffuse, specular, emission and shininess.
void apply_material(const helicopter::Material& material);

// The helicopter's surfaces uploaded, part by part (indices match model.parts).
struct SurfaceHandle {
  MeshHandle mesh;
  helicopter::Material material;
  helicopter::TextureSlot texture = helicopter::TextureSlot::None;
};
struct ModelHandle {
  const helicopter::Model* model = nullptr;  // must outlive the handle
  std::vector<std::vector<SurfaceHandle>> parts;
  std::vector<std::vector<std::size_t>> children;  // part index -> its child parts
};

ModelHandle upload(const helicopter::Model& model);
void release(ModelHandle& handle);

// How a part's surfaces are drawn.
struct DrawStyle {
  bool materials = false;  // lit drawing: glMaterialfv per surface (else vertex colors, unlit)
  bool bare = false;       // positions only (shadow/stencil passes); overrides the above
  Vec3f tint{1, 1, 1};     // multiplies ambient and diffuse of the textured (livery) surfaces: tells helicopters apart
  // Texture object for a slot (0: untextured). Unset: no textures.
  std::function<GLuint(helicopter::TextureSlot)> texture;
};

// Draws one part's surfaces at the current modelview (no transform of its own).
void draw_part(const ModelHandle& handle, std::size_t part, const DrawStyle& style);
// Draws the whole helicopter at the current modelview: for each part, glPushMatrix, one
// glMultMatrixf(edge transform), its surfaces, its children, glPopMatrix. `angles` holds one joint
// angle (degrees) per part, as Model::rest_angles().
void draw(const ModelHandle& handle, std::span<const double> angles, const DrawStyle& style);

}  // namespace cglab::gl
