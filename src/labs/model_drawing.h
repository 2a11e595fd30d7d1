// The helicopter model drawn with legacy GL (Assignments 2 and 3, shared by the rotations and
// flight labs): its surfaces uploaded once, part by part, through gl/mesh.h, and the model drawn as
// a glPushMatrix/glMultMatrixf/glPopMatrix walk of its part hierarchy. The walk lives here, not in
// gl/, so gl/ stays generic and depends on no model (docs/architecture.md, "Enforced layers").
// Every modelview call of the walk goes through TracedStack, which also records it into a
// MatrixStackTrace (labs/matrix_stack_trace.h) when the view keeps one: the panel's live tree of
// the matrix stack is what was drawn, call for call.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "gl/mesh.h"
#include "helicopter/helicopter_model.h"
#include "labs/matrix_stack_trace.h"

namespace cglab {

// The helicopter's surfaces uploaded, part by part (indices match model.parts).
struct SurfaceHandle {
  gl::MeshHandle mesh;
  geometry::Material material;
  geometry::TextureSlot texture = geometry::TextureSlot::None;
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
  std::function<GLuint(geometry::TextureSlot)> texture;
};

// The modelview-stack calls of a view, each issued to GL and, when a trace is given, recorded there
// with the matrix it multiplies on. node() marks where a named element's geometry is drawn and
// records GL's own modelview there (glGetFloatv), so the trace can be checked against GL.
class TracedStack {
 public:
  explicit TracedStack(MatrixStackTrace* trace = nullptr) : trace_(trace) {}
  MatrixStackTrace* trace() const { return trace_; }
  void load_identity();                                                   // glLoadIdentity
  void push();                                                            // glPushMatrix
  void pop();                                                             // glPopMatrix
  void mult(const Mat4d& matrix, std::string text = "glMultMatrixf(M)");  // glMultMatrixf
  void translate(const Vec3d& offset);                                    // glTranslatef
  // Records a transform the caller has just issued to GL itself (e.g. a scheme's glRotatef).
  void issued(std::string text, const Mat4d& effect);
  void node(std::string name);

 private:
  MatrixStackTrace* trace_;
};

// Draws one part's surfaces at the current modelview (no transform of its own).
void draw_model_part(const ModelHandle& handle, std::size_t part, const ModelDrawStyle& style);
// Draws the whole helicopter at the current modelview: for each part, glPushMatrix, one
// glMultMatrixf(edge transform), its surfaces, its children, glPopMatrix. `angles` holds one joint
// angle (degrees) per part, as Model::rest_angles(). With a traced stack, each part is a node
// named `prefix` + "/" + its path ("body" for the body).
void draw_model(const ModelHandle& handle, std::span<const double> angles, const ModelDrawStyle& style);
void draw_model(const ModelHandle& handle, std::span<const double> angles, const ModelDrawStyle& style,
                TracedStack& stack, const std::string& prefix);

}  // namespace cglab
