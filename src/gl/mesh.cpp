// See mesh.h.
#include "gl/mesh.h"

namespace cglab::gl {

namespace {

GLuint compile(const helicopter::Mesh& mesh, bool attributes) {
  const GLuint list = glGenLists(1);
  const GLsizei stride = sizeof(helicopter::Vertex);
  const auto* base = reinterpret_cast<const char*>(mesh.vertices.data());
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, stride, base + offsetof(helicopter::Vertex, position));
  if (attributes) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, stride, base + offsetof(helicopter::Vertex, normal));
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, stride, base + offsetof(helicopter::Vertex, uv));
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, stride, base + offsetof(helicopter::Vertex, color));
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

Vec4f tinted(const Vec4f& c, const Vec3f& t) { return {c.x * t.x, c.y * t.y, c.z * t.z, c.w}; }

void draw_subtree(const ModelHandle& handle, std::size_t part, std::span<const double> angles, const DrawStyle& style) {
  glPushMatrix();
  mult_matrix(handle.model->edge_transform(part, angles[part]));
  draw_part(handle, part, style);
  for (const std::size_t child : handle.children[part]) draw_subtree(handle, child, angles, style);
  glPopMatrix();
}

}  // namespace

MeshHandle upload(const helicopter::Mesh& mesh) {
  return {compile(mesh, true), compile(mesh, false), mesh.triangle_count()};
}

void draw(const MeshHandle& mesh) { glCallList(mesh.full); }
void draw_bare(const MeshHandle& mesh) { glCallList(mesh.bare); }

void release(MeshHandle& mesh) {
  if (mesh.full) glDeleteLists(mesh.full, 1);
  if (mesh.bare) glDeleteLists(mesh.bare, 1);
  mesh = {};
}

void apply_material(const helicopter::Material& m) {
  set_material(GL_AMBIENT, m.ambient);
  set_material(GL_DIFFUSE, m.diffuse);
  set_material(GL_SPECULAR, m.specular);
  set_material(GL_EMISSION, m.emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

ModelHandle upload(const helicopter::Model& model) {
  ModelHandle handle;
  handle.model = &model;
  handle.parts.resize(model.parts.size());
  handle.children.resize(model.parts.size());
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    for (const auto& s : model.parts[i].surfaces) handle.parts[i].push_back({upload(s.mesh), s.material, s.texture});
    if (model.parts[i].parent >= 0) handle.children[static_cast<std::size_t>(model.parts[i].parent)].push_back(i);
  }
  return handle;
}

void release(ModelHandle& handle) {
  for (auto& part : handle.parts)
    for (auto& s : part) release(s.mesh);
  handle = {};
}

void draw_part(const ModelHandle& handle, std::size_t part, const DrawStyle& style) {
  for (const auto& s : handle.parts[part]) {
    if (style.bare) {
      draw_bare(s.mesh);
      continue;
    }
    const GLuint texture = style.texture ? style.texture(s.texture) : 0;
    if (texture) {
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, texture);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);  // lighting stays visible
    }
    if (style.materials) {
      helicopter::Material m = s.material;
      if (s.texture != helicopter::TextureSlot::None) {
        m.ambient = tinted(m.ambient, style.tint);
        m.diffuse = tinted(m.diffuse, style.tint);
      }
      apply_material(m);
    }
    draw(s.mesh);
    if (texture) glDisable(GL_TEXTURE_2D);
  }
}

void draw(const ModelHandle& handle, std::span<const double> angles, const DrawStyle& style) {
  draw_subtree(handle, 0, angles, style);
}

}  // namespace cglab::gl
