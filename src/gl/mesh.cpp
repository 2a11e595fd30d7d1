// See mesh.h.
#include "gl/mesh.h"

namespace cglab::gl {

namespace {

GLuint compile(const geometry::Mesh& mesh, bool attributes) {
  const GLuint list = glGenLists(1);
  const GLsizei stride = sizeof(geometry::Vertex);
  const auto* base = reinterpret_cast<const char*>(mesh.vertices.data());
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, stride, base + offsetof(geometry::Vertex, position));
  if (attributes) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, stride, base + offsetof(geometry::Vertex, normal));
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, stride, base + offsetof(geometry::Vertex, uv));
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, stride, base + offsetof(geometry::Vertex, color));
  }
  glNewList(list, GL_COMPILE);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
  glEndList();
  glPopClientAttrib();
  return list;
}

void set_material(GLenum name, const Vec4f& v) {
  const float rgba[4] = {v.x, v.y, v.z, v.w};
  glMaterialfv(GL_FRONT_AND_BACK, name, rgba);
}

}  // namespace

MeshHandle upload(const geometry::Mesh& mesh) {
  return {compile(mesh, true), compile(mesh, false), mesh.triangle_count()};
}

void draw(const MeshHandle& mesh) { glCallList(mesh.full); }
void draw_bare(const MeshHandle& mesh) { glCallList(mesh.bare); }

void release(MeshHandle& mesh) {
  if (mesh.full) glDeleteLists(mesh.full, 1);
  if (mesh.bare) glDeleteLists(mesh.bare, 1);
  mesh = {};
}

void apply_material(const geometry::Material& m) {
  set_material(GL_AMBIENT, m.ambient);
  set_material(GL_DIFFUSE, m.diffuse);
  set_material(GL_SPECULAR, m.specular);
  set_material(GL_EMISSION, m.emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

}  // namespace cglab::gl
