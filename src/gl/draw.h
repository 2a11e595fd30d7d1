// Small drawing helpers shared by the 3D labs: coordinate axes with arrowheads (x red, y green,
// z blue), a small sphere (the light's marker), immediate-mode mesh drawing for one-off objects,
// and textures made from core/image.h images.
#pragma once

#include "core/image.h"
#include "geometry/mesh.h"
#include "gl/gl.h"

namespace cglab::gl {

// Axes from the origin of the current modelview: x red, y green, z blue, each a line of `length`
// with a cone arrowhead. Unlit and untextured whatever the current state (restored afterwards).
void draw_axes(double length, float line_width = 2.f);

// A sphere of `radius` at the origin (normals included), drawn immediately. The color comes from
// the caller (glColor unlit, glMaterialfv lit).
void draw_sphere(double radius);

// A mesh drawn with glBegin/glEnd (normals, texture coordinates; colors only if asked) — for
// objects too small or too rarely drawn to deserve a display list.
void draw_immediate(const geometry::Mesh& mesh, bool with_colors);

// For the life of the object, drawing is in window pixels: projection glOrtho(0, width, 0, height,
// −1, 1) and an identity modelview, both pushed and popped again (the matrix mode is left at
// GL_MODELVIEW). For overlays: legends, teaching marks, composited layers.
class PixelProjection {
 public:
  PixelProjection(int width, int height);
  ~PixelProjection();
  PixelProjection(const PixelProjection&) = delete;
  PixelProjection& operator=(const PixelProjection&) = delete;
};

// A 2D texture from an RGB/RGBA/gray image (power-of-two sides expected by the labs), repeating,
// mipmapped (bilinear within the nearest level). Returns the texture object; free with release_texture.
GLuint upload_texture(const Image& image);
void release_texture(GLuint& texture);

}  // namespace cglab::gl
