// The helicopter model drawn with legacy GL (Assignments 2 and 3, shared by the rotations and
// flight labs): its surfaces uploaded once, part by part, through gl/mesh.h, and the model drawn as
// a glPushMatrix/glMultMatrixf/glPopMatrix walk of its part hierarchy. The walk lives here, not in
// gl/, so gl/ stays generic and depends on no model (docs/architecture.md, "Enforced layers").
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "gl/mesh.h"
#include "helicopter/helicopter_model.h"

namespace cglab {

// The helicopter's surfaces uploaded, part by part (indices match model.parts).
struct SurfaceHandle {
  gl::MeshHandle mesh;
  helicopter::Material material;
  helicopter::TextureSlot texture = helicopter::TextureSlot::None;
};
struct ModelHandle {
  const helicopter::Model* model = nullptr;  // must outlive the handle
  std::vector<std::vector<SurfaceHandle>> parts;
  std::vector<std::vector<std::size_t>> children;  // part index -> its child parts
};

ModelHandle upload_model(const helicopter::Model& model);
void release_model(ModelHandle& handle);

// How a part's surfaces are drawn.
struct ModelDrawStyle {
  bool materials = false;  // lit drawing: glMaterialfv per surface (else vertex colors, unlit)
  bool bare = false;       // positions only (shadow/stencil passes); overrides the above
  Vec3f tint{1, 1, 1};     // multiplies ambient and diffuse of the textured (livery) surfaces: tells helicopters apart
  // Texture object for a slot (0: untextured). Unset: no textures.
  std::function<GLuint(helicopter::TextureSlot)> texture;
};

// Draws one part's surfaces at the current modelview (no transform of its own).
void draw_model_part(const ModelHandle& handle, std::size_t part, const ModelDrawStyle& style);
// Draws the whole helicopter at the current modelview: for each part, glPushMatrix, one
// glMultMatrixf(edge transform), its surfaces, its children, glPopMatrix. `angles` holds one joint
// angle (degrees) per part, as Model::rest_angles().
void draw_model(const ModelHandle& handle, std::span<const double> angles, const ModelDrawStyle& style);

}  // namespace cglab
