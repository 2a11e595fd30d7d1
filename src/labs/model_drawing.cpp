// See model_drawing.h.
#include "labs/model_drawing.h"

#include <cstdio>

namespace cglab {

namespace {

Vec4f tinted(const Vec4f& c, const Vec3f& t) { return {c.x * t.x, c.y * t.y, c.z * t.z, c.w}; }

void draw_subtree(const ModelHandle& handle, std::size_t part, std::span<const double> angles,
                  const ModelDrawStyle& style, TracedStack& stack, const std::string& prefix) {
  const helicopter::Part& p = handle.model->parts[part];
  stack.push();
  char text[96];
  std::snprintf(text, sizeof text, "glMultMatrixf(attachment * R(%.1f deg))", angles[part]);
  stack.mult(handle.model->edge_transform(part, angles[part]), text);
  if (stack.trace()) stack.node(prefix + "/" + (p.path.empty() ? p.name : p.path));
  draw_model_part(handle, part, style);
  for (const std::size_t child : handle.children[part]) draw_subtree(handle, child, angles, style, stack, prefix);
  stack.pop();
}

}  // namespace

ModelHandle upload_model(const helicopter::Model& model) {
  ModelHandle handle;
  handle.model = &model;
  handle.parts.resize(model.parts.size());
  handle.children.resize(model.parts.size());
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    for (const auto& s : model.parts[i].surfaces)
      handle.parts[i].push_back({gl::upload(s.mesh), s.material, s.texture});
    if (model.parts[i].parent >= 0) handle.children[static_cast<std::size_t>(model.parts[i].parent)].push_back(i);
  }
  return handle;
}

void release_model(ModelHandle& handle) {
  for (auto& part : handle.parts)
    for (auto& s : part) gl::release(s.mesh);
  handle = {};
}

void draw_model_part(const ModelHandle& handle, std::size_t part, const ModelDrawStyle& style) {
  for (const auto& s : handle.parts[part]) {
    if (style.bare) {
      gl::draw_bare(s.mesh);
      continue;
    }
    const GLuint texture = style.texture ? style.texture(s.texture) : 0;
    if (texture) {
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, texture);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);  // lighting stays visible
    }
    if (style.materials) {
      geometry::Material m = s.material;
      if (s.texture != geometry::TextureSlot::None) {
        m.ambient = tinted(m.ambient, style.tint);
        m.diffuse = tinted(m.diffuse, style.tint);
      }
      gl::apply_material(m);
    }
    gl::draw(s.mesh);
    if (texture) glDisable(GL_TEXTURE_2D);
  }
}

void draw_model(const ModelHandle& handle, std::span<const double> angles, const ModelDrawStyle& style) {
  TracedStack untraced;
  draw_subtree(handle, 0, angles, style, untraced, "");
}

void draw_model(const ModelHandle& handle, std::span<const double> angles, const ModelDrawStyle& style,
                TracedStack& stack, const std::string& prefix) {
  draw_subtree(handle, 0, angles, style, stack, prefix);
}

void TracedStack::load_identity() {
  glLoadIdentity();
  if (trace_) trace_->load("glLoadIdentity()", Mat4d::identity());
}

void TracedStack::push() {
  glPushMatrix();
  if (trace_) trace_->push();
}

void TracedStack::pop() {
  glPopMatrix();
  if (trace_) trace_->pop();
}

void TracedStack::mult(const Mat4d& matrix, std::string text) {
  gl::mult_matrix(matrix);
  if (trace_) trace_->transform(std::move(text), matrix);
}

void TracedStack::translate(const Vec3d& offset) {
  glTranslatef(static_cast<float>(offset.x), static_cast<float>(offset.y), static_cast<float>(offset.z));
  if (!trace_) return;
  char text[96];
  std::snprintf(text, sizeof text, "glTranslatef(%g, %g, %g)", offset.x, offset.y, offset.z);
  trace_->transform(text, translation(offset));
}

void TracedStack::issued(std::string text, const Mat4d& effect) {
  if (trace_) trace_->transform(std::move(text), effect);
}

void TracedStack::node(std::string name) {
  if (trace_) trace_->node(std::move(name), gl::current_modelview());
}

}  // namespace cglab
