// See legacy_gl.h: every legacy entry point the labs call, kept as legacy GL's state
// (legacy_gl_state.h) and drawn as one WebGL draw of plain vertices through the fixed-function
// program; glDrawPixels becomes a textured quad.
#define CGLAB_WEB_GL_IMPLEMENTATION
#include "gl/web/legacy_gl_state.h"

#include <algorithm>
#include <array>
#include <cmath>

using namespace cglab;
using namespace cglab::gl::web;
using namespace cglab::gl::web::detail;

// A state call made while a display list is compiled goes into the list instead (and, under
// GL_COMPILE_AND_EXECUTE, runs too): `call` is the same call, run again by glCallList. Pointer
// arguments are copied first (CGLAB_COPY), as GL copies them into the list.
#define CGLAB_RECORDED(call) \
  if (compiling_list() && recorded([=] { call; })) return
namespace {
template <std::size_t N> std::array<GLfloat, N> copied(const GLfloat* v) {
  std::array<GLfloat, N> a{};
  std::copy_n(v, N, a.begin());
  return a;
}
template <std::size_t N> std::array<GLdouble, N> copied(const GLdouble* v) {
  std::array<GLdouble, N> a{};
  std::copy_n(v, N, a.begin());
  return a;
}
// How many values glLightfv / glMaterialfv / glLightModelfv read for `name`.
std::size_t values_of(GLenum name) {
  switch (name) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    default:
      return 1;
  }
}
std::array<GLfloat, 4> parameter_values(GLenum name, const GLfloat* v) {
  std::array<GLfloat, 4> a{};
  std::copy_n(v, values_of(name), a.begin());
  return a;
}
}  // namespace

// --- capabilities -------------------------------------------------------------------------------
void cglab_web_glEnable(GLenum cap) {
  CGLAB_RECORDED(cglab_web_glEnable(cap));
  set_cap(cap, true);
}
void cglab_web_glDisable(GLenum cap) {
  CGLAB_RECORDED(cglab_web_glDisable(cap));
  set_cap(cap, false);
}
GLboolean cglab_web_glIsEnabled(GLenum cap) {
  const State& s = context().state;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kLights) return s.lights[cap - GL_LIGHT0].enabled;
  switch (cap) {
    case GL_LIGHTING:
      return s.lighting;
    case GL_TEXTURE_2D:
      return s.texture_2d;
    case GL_COLOR_MATERIAL:
      return s.color_material;
    case GL_NORMALIZE:
      return s.normalize;
    case GL_RESCALE_NORMAL:
      return s.rescale_normal;
    default:
      return is_real_cap(cap) ? glIsEnabled(cap) : GL_FALSE;
  }
}

// --- immediate mode -----------------------------------------------------------------------------
void cglab_web_glBegin(GLenum mode) {
  Context& c = context();
  c.in_begin = true, c.begin_mode = mode;
  c.immediate.clear();
}
void cglab_web_glEnd() {
  Context& c = context();
  c.in_begin = false;
  draw_vertices(c.begin_mode, std::move(c.immediate), kHasColor | kHasNormal | kHasTexCoord);
  c.immediate = {};
}
namespace {
void vertex(float x, float y, float z) {
  Context& c = context();
  Vertex v = c.state.current;
  v.position = {x, y, z, 1};
  if (c.in_begin) c.immediate.push_back(v);
}
}  // namespace
void cglab_web_glVertex2d(GLdouble x, GLdouble y) { vertex(static_cast<float>(x), static_cast<float>(y), 0); }
void cglab_web_glVertex2f(GLfloat x, GLfloat y) { vertex(x, y, 0); }
void cglab_web_glVertex2i(GLint x, GLint y) { vertex(static_cast<float>(x), static_cast<float>(y), 0); }
void cglab_web_glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void cglab_web_glVertex3f(GLfloat x, GLfloat y, GLfloat z) { vertex(x, y, z); }
void cglab_web_glVertex3fv(const GLfloat* v) { vertex(v[0], v[1], v[2]); }
void cglab_web_glVertex3dv(const GLdouble* v) { cglab_web_glVertex3d(v[0], v[1], v[2]); }
// Between glBegin and glEnd the vertices carry their attributes; outside, inside a list, the
// attribute is recorded and also set, for the list's own later vertices (glEndList puts the
// current attributes back under GL_COMPILE).
#define CGLAB_RECORDED_ATTRIBUTE(call) \
  if (compiling_list() && !context().in_begin) recorded([=] { call; })
void cglab_web_glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  CGLAB_RECORDED_ATTRIBUTE(cglab_web_glColor4f(r, g, b, a));
  context().state.current.color = {r, g, b, a};
}
void cglab_web_glColor3f(GLfloat r, GLfloat g, GLfloat b) { cglab_web_glColor4f(r, g, b, 1); }
void cglab_web_glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  cglab_web_glColor4f(r / 255.f, g / 255.f, b / 255.f, a / 255.f);
}
void cglab_web_glColor3ub(GLubyte r, GLubyte g, GLubyte b) { cglab_web_glColor4ub(r, g, b, 255); }
void cglab_web_glColor3fv(const GLfloat* v) { cglab_web_glColor4f(v[0], v[1], v[2], 1); }
void cglab_web_glColor4fv(const GLfloat* v) { cglab_web_glColor4f(v[0], v[1], v[2], v[3]); }
void cglab_web_glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  CGLAB_RECORDED_ATTRIBUTE(cglab_web_glNormal3f(x, y, z));
  context().state.current.normal = {x, y, z};
}
void cglab_web_glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  cglab_web_glNormal3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}
void cglab_web_glTexCoord2f(GLfloat s, GLfloat t) {
  CGLAB_RECORDED_ATTRIBUTE(cglab_web_glTexCoord2f(s, t));
  context().state.current.texcoord = {s, t};
}
void cglab_web_glTexCoord2d(GLdouble s, GLdouble t) {
  cglab_web_glTexCoord2f(static_cast<float>(s), static_cast<float>(t));
}

// --- matrices -----------------------------------------------------------------------------------
void cglab_web_glMatrixMode(GLenum mode) {
  CGLAB_RECORDED(cglab_web_glMatrixMode(mode));
  context().matrix_mode = mode;
}
void cglab_web_glLoadIdentity() {
  CGLAB_RECORDED(cglab_web_glLoadIdentity());
  current_matrix() = Mat4d::identity();
}
void cglab_web_glPushMatrix() {
  CGLAB_RECORDED(cglab_web_glPushMatrix());
  matrix_stack().push_back(current_matrix());
}
void cglab_web_glPopMatrix() {
  CGLAB_RECORDED(cglab_web_glPopMatrix());
  if (matrix_stack().size() > 1) matrix_stack().pop_back();
}
void cglab_web_glLoadMatrixd(const GLdouble* m) {
  const auto copy = copied<16>(m);
  CGLAB_RECORDED(cglab_web_glLoadMatrixd(copy.data()));
  current_matrix() = Mat4d::from_column_major(m);
}
void cglab_web_glLoadMatrixf(const GLfloat* m) {
  cglab_web_glLoadMatrixd(Mat4f::from_column_major(m).cast<double>().data());
}
void cglab_web_glMultMatrixd(const GLdouble* m) {
  const auto copy = copied<16>(m);
  CGLAB_RECORDED(cglab_web_glMultMatrixd(copy.data()));
  multiply(Mat4d::from_column_major(m));
}
void cglab_web_glMultMatrixf(const GLfloat* m) {
  cglab_web_glMultMatrixd(Mat4f::from_column_major(m).cast<double>().data());
}
void cglab_web_glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  CGLAB_RECORDED(cglab_web_glFrustum(l, r, b, t, n, f));
  multiply(frustum(l, r, b, t, n, f));
}
void cglab_web_glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  CGLAB_RECORDED(cglab_web_glOrtho(l, r, b, t, n, f));
  multiply(ortho(l, r, b, t, n, f));
}
void cglab_web_glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  CGLAB_RECORDED(cglab_web_glTranslated(x, y, z));
  multiply(translation(Vec3d{x, y, z}));
}
void cglab_web_glTranslatef(GLfloat x, GLfloat y, GLfloat z) { cglab_web_glTranslated(x, y, z); }
void cglab_web_glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  CGLAB_RECORDED(cglab_web_glRotated(angle, x, y, z));
  multiply(rotation_axis_angle(Vec3d{x, y, z}, angle * kDegrees));
}
void cglab_web_glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) { cglab_web_glRotated(angle, x, y, z); }
void cglab_web_glScaled(GLdouble x, GLdouble y, GLdouble z) {
  CGLAB_RECORDED(cglab_web_glScaled(x, y, z));
  multiply(scale(Vec3d{x, y, z}));
}
void cglab_web_glScalef(GLfloat x, GLfloat y, GLfloat z) { cglab_web_glScaled(x, y, z); }

void cglab_web_glGetDoublev(GLenum name, GLdouble* out) {
  const Context& c = context();
  const Mat4d* m = name == GL_MODELVIEW_MATRIX ? &c.modelview.back()
                                               : (name == GL_PROJECTION_MATRIX ? &c.projection.back() : nullptr);
  if (m) {
    for (std::size_t i = 0; i < 16; ++i) out[i] = m->c[i];
    return;
  }
  GLfloat f[16] = {};
  cglab_web_glGetFloatv(name, f);
  for (int i = 0; i < 4; ++i) out[i] = f[i];
}
void cglab_web_glGetFloatv(GLenum name, GLfloat* out) {
  const Context& c = context();
  const State& s = c.state;
  switch (name) {
    case GL_MODELVIEW_MATRIX:
    case GL_PROJECTION_MATRIX: {
      const Mat4d& m = name == GL_MODELVIEW_MATRIX ? c.modelview.back() : c.projection.back();
      for (std::size_t i = 0; i < 16; ++i) out[i] = static_cast<float>(m.c[i]);
      return;
    }
    case GL_CURRENT_COLOR:
      std::memcpy(out, &s.current.color, sizeof(float) * 4);
      return;
    case GL_LINE_WIDTH:
      *out = s.line_width;
      return;
    case GL_POINT_SIZE:
      *out = s.point_size;
      return;
    default:
      glGetFloatv(name, out);
  }
}

// --- user clip plane (GL_CLIP_PLANE0 only: the flight lab's shadow pass) ------------------------
void cglab_web_glClipPlane(GLenum plane, const GLdouble* equation) {
  if (plane != GL_CLIP_PLANE0) return;
  const auto copy = copied<4>(equation);
  CGLAB_RECORDED(cglab_web_glClipPlane(plane, copy.data()));
  // Stored in eye coordinates, as GL does: the plane times the inverse of the current modelview.
  const Vec4d eye =
      transpose(inverse(context().modelview.back())) * Vec4d(equation[0], equation[1], equation[2], equation[3]);
  context().state.clip_plane0_eye = {static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z),
                                     static_cast<float>(eye.w)};
}

// --- lighting -----------------------------------------------------------------------------------
void cglab_web_glLightfv(GLenum light, GLenum name, const GLfloat* v) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kLights) return;
  const auto copy = parameter_values(name, v);
  CGLAB_RECORDED(cglab_web_glLightfv(light, name, copy.data()));
  Context& c = context();
  Light& l = c.state.lights[light - GL_LIGHT0];
  const Mat4d& mv = c.modelview.back();
  switch (name) {
    case GL_AMBIENT:
      l.ambient = rgba(v);
      break;
    case GL_DIFFUSE:
      l.diffuse = rgba(v);
      break;
    case GL_SPECULAR:
      l.specular = rgba(v);
      break;
    case GL_POSITION: {  // stored in eye coordinates, as GL does
      const Vec4d p = mv * Vec4d(v[0], v[1], v[2], v[3]);
      l.eye_position = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
                        static_cast<float>(p.w)};
      break;
    }
    case GL_SPOT_DIRECTION:
      l.eye_spot_direction = Vec3f(transform_direction(mv, Vec3d(v[0], v[1], v[2])));
      break;
    default:
      cglab_web_glLightf(light, name, v[0]);
  }
}
void cglab_web_glLightf(GLenum light, GLenum name, GLfloat v) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kLights) return;
  CGLAB_RECORDED(cglab_web_glLightf(light, name, v));
  Light& l = context().state.lights[light - GL_LIGHT0];
  switch (name) {
    case GL_CONSTANT_ATTENUATION:
      l.attenuation.x = v;
      break;
    case GL_LINEAR_ATTENUATION:
      l.attenuation.y = v;
      break;
    case GL_QUADRATIC_ATTENUATION:
      l.attenuation.z = v;
      break;
    case GL_SPOT_EXPONENT:
      l.spot_exponent = v;
      break;
    case GL_SPOT_CUTOFF:
      l.spot_cutoff = v;
      break;
    default:
      break;
  }
}
void cglab_web_glLightModelfv(GLenum name, const GLfloat* v) {
  const auto copy = parameter_values(name, v);
  CGLAB_RECORDED(cglab_web_glLightModelfv(name, copy.data()));
  State& s = context().state;
  if (name == GL_LIGHT_MODEL_AMBIENT)
    s.scene_ambient = rgba(v);
  else
    cglab_web_glLightModeli(name, static_cast<GLint>(v[0]));
}
void cglab_web_glLightModeli(GLenum name, GLint v) {
  CGLAB_RECORDED(cglab_web_glLightModeli(name, v));
  State& s = context().state;
  if (name == GL_LIGHT_MODEL_LOCAL_VIEWER)
    s.local_viewer = v != 0;
  else if (name == GL_LIGHT_MODEL_COLOR_CONTROL)
    s.separate_specular = v == GL_SEPARATE_SPECULAR_COLOR;
}
void cglab_web_glMaterialfv(GLenum face /*front and back are one here*/, GLenum name, const GLfloat* v) {
  const auto copy = parameter_values(name, v);
  CGLAB_RECORDED(cglab_web_glMaterialfv(face, name, copy.data()));
  Material& m = context().state.material;
  switch (name) {
    case GL_AMBIENT:
      m.ambient = rgba(v);
      break;
    case GL_DIFFUSE:
      m.diffuse = rgba(v);
      break;
    case GL_AMBIENT_AND_DIFFUSE:
      m.ambient = m.diffuse = rgba(v);
      break;
    case GL_SPECULAR:
      m.specular = rgba(v);
      break;
    case GL_EMISSION:
      m.emission = rgba(v);
      break;
    case GL_SHININESS:
      m.shininess = v[0];
      break;
    default:
      break;
  }
}
void cglab_web_glMaterialf(GLenum face, GLenum name, GLfloat v) { cglab_web_glMaterialfv(face, name, &v); }
void cglab_web_glColorMaterial(GLenum face, GLenum mode) {
  CGLAB_RECORDED(cglab_web_glColorMaterial(face, mode));
  context().state.color_material_mode = mode;
}
// GL_FLAT: the program's flat colours from the provoking vertex (legacy_gl_state.cpp, to_webgl).
void cglab_web_glShadeModel(GLenum mode) {
  CGLAB_RECORDED(cglab_web_glShadeModel(mode));
  context().state.flat = mode == GL_FLAT;
}
void cglab_web_glTexEnvi(GLenum target, GLenum name, GLint v) {
  CGLAB_RECORDED(cglab_web_glTexEnvi(target, name, v));
  if (name == GL_TEXTURE_ENV_MODE) context().state.texture_env_mode = v;
}
void cglab_web_glPointSize(GLfloat size) {
  CGLAB_RECORDED(cglab_web_glPointSize(size));
  context().state.point_size = size;
}
void cglab_web_glLineWidth(GLfloat width) {
  CGLAB_RECORDED(cglab_web_glLineWidth(width));
  context().state.line_width = width;
}

// --- WebGL's own state calls, renamed so that a display list records them --------------------------
#define CGLAB_RECORDED_WEBGL(name, parameters, arguments) \
  void cglab_web_##name parameters {                      \
    CGLAB_RECORDED(cglab_web_##name arguments);           \
    name arguments;                                       \
  }
CGLAB_RECORDED_WEBGL(glBlendFunc, (GLenum source, GLenum destination), (source, destination))
CGLAB_RECORDED_WEBGL(glDepthFunc, (GLenum function), (function))
CGLAB_RECORDED_WEBGL(glDepthMask, (GLboolean flag), (flag))
CGLAB_RECORDED_WEBGL(glCullFace, (GLenum face), (face))
CGLAB_RECORDED_WEBGL(glFrontFace, (GLenum mode), (mode))
CGLAB_RECORDED_WEBGL(glColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a), (r, g, b, a))
CGLAB_RECORDED_WEBGL(glPolygonOffset, (GLfloat factor, GLfloat units), (factor, units))
CGLAB_RECORDED_WEBGL(glClear, (GLbitfield mask), (mask))
CGLAB_RECORDED_WEBGL(glClearColor, (GLfloat r, GLfloat g, GLfloat b, GLfloat a), (r, g, b, a))
#undef CGLAB_RECORDED_WEBGL

// --- client arrays ------------------------------------------------------------------------------
namespace {
ClientArray* client_array(GLenum array) {
  ClientState& c = context().client;
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &c.vertex;
    case GL_NORMAL_ARRAY:
      return &c.normal;
    case GL_COLOR_ARRAY:
      return &c.color;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.texcoord;
    default:
      return nullptr;
  }
}
void set_pointer(ClientArray& a, GLint size, GLenum type, GLsizei stride, const void* p) {
  a.size = size, a.type = type, a.stride = stride, a.pointer = p, a.buffer = context().array_buffer;
}
}  // namespace
void cglab_web_glEnableClientState(GLenum array) {
  if (ClientArray* a = client_array(array)) a->enabled = true;
}
void cglab_web_glDisableClientState(GLenum array) {
  if (ClientArray* a = client_array(array)) a->enabled = false;
}
void cglab_web_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(context().client.vertex, size, type, stride, p);
}
void cglab_web_glNormalPointer(GLenum type, GLsizei stride, const void* p) {
  set_pointer(context().client.normal, 3, type, stride, p);
}
void cglab_web_glColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(context().client.color, size, type, stride, p);
}
void cglab_web_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(context().client.texcoord, size, type, stride, p);
}

void cglab_web_glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (!context().client.vertex.enabled || count <= 0) return;
  std::vector<Vertex> v;
  v.reserve(static_cast<std::size_t>(count));
  for (GLsizei i = 0; i < count; ++i) v.push_back(array_vertex(static_cast<std::size_t>(first + i)));
  draw_vertices(mode, std::move(v), array_attributes());
}
void cglab_web_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  if (!context().client.vertex.enabled || count <= 0) return;
  std::vector<Vertex> v = type == GL_UNSIGNED_INT     ? gather_indexed<std::uint32_t>(count, indices)
                          : type == GL_UNSIGNED_SHORT ? gather_indexed<std::uint16_t>(count, indices)
                                                      : gather_indexed<std::uint8_t>(count, indices);
  draw_vertices(mode, std::move(v), array_attributes());
}

// --- buffer objects: WebGL's, with a copy of GL_ARRAY_BUFFER contents for client arrays ---------
void cglab_web_glBindBuffer(GLenum target, GLuint buffer) {
  if (target == GL_ARRAY_BUFFER) context().array_buffer = buffer;
  glBindBuffer(target, buffer);
}
void cglab_web_glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  Context& c = context();
  if (target == GL_ARRAY_BUFFER && c.array_buffer) {
    auto& copy = c.buffers[c.array_buffer];
    copy.assign(static_cast<std::size_t>(size), 0);
    if (data) std::memcpy(copy.data(), data, static_cast<std::size_t>(size));
    return;  // the labs' arrays are drawn from the copy; WebGL never needs this buffer
  }
  glBufferData(target, size, data, usage);
}
void cglab_web_glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  Context& c = context();
  if (target == GL_ARRAY_BUFFER && c.array_buffer) {
    auto& copy = c.buffers[c.array_buffer];
    if (copy.size() < static_cast<std::size_t>(offset + size)) copy.resize(static_cast<std::size_t>(offset + size));
    std::memcpy(copy.data() + offset, data, static_cast<std::size_t>(size));
    return;
  }
  glBufferSubData(target, offset, size, data);
}
void cglab_web_glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  for (GLsizei i = 0; i < n; ++i) context().buffers.erase(buffers[i]);
  glDeleteBuffers(n, buffers);
}

// --- attribute stacks ---------------------------------------------------------------------------
void cglab_web_glPushAttrib(GLbitfield mask) {
  CGLAB_RECORDED(cglab_web_glPushAttrib(mask));
  context().attrib_stack.push_back({mask, context().state, read_real_state(mask)});
}
void cglab_web_glPopAttrib() {
  CGLAB_RECORDED(cglab_web_glPopAttrib());
  Context& c = context();
  if (c.attrib_stack.empty()) return;
  const auto saved = c.attrib_stack.back();
  c.attrib_stack.pop_back();
  State& s = c.state;
  const State& o = saved.state;
  const RealState& r = saved.real;
  const GLbitfield m = saved.mask;
  if (m & GL_ENABLE_BIT) {
    s.lighting = o.lighting, s.texture_2d = o.texture_2d, s.color_material = o.color_material;
    s.normalize = o.normalize, s.rescale_normal = o.rescale_normal, s.clip_plane0 = o.clip_plane0;
    for (int i = 0; i < kLights; ++i) s.lights[i].enabled = o.lights[i].enabled;
    enable_real(GL_DEPTH_TEST, r.depth_test), enable_real(GL_CULL_FACE, r.cull_face), enable_real(GL_BLEND, r.blend);
    enable_real(GL_STENCIL_TEST, r.stencil_test), enable_real(GL_SCISSOR_TEST, r.scissor_test);
  }
  if (m & GL_CURRENT_BIT) s.current = o.current, s.raster_x = o.raster_x, s.raster_y = o.raster_y;
  if (m & GL_LIGHTING_BIT) {
    for (int i = 0; i < kLights; ++i) {
      const bool enabled = s.lights[i].enabled;
      s.lights[i] = o.lights[i];
      s.lights[i].enabled = (m & GL_ENABLE_BIT) ? o.lights[i].enabled : enabled;
    }
    s.lighting = o.lighting, s.color_material = o.color_material;
    s.material = o.material, s.scene_ambient = o.scene_ambient, s.local_viewer = o.local_viewer;
    s.separate_specular = o.separate_specular, s.color_material_mode = o.color_material_mode;
    s.flat = o.flat;
  }
  if (m & GL_LINE_BIT) s.line_width = o.line_width;
  if (m & GL_POINT_BIT) s.point_size = o.point_size;
  if (m & GL_PIXEL_MODE_BIT) s.zoom_x = o.zoom_x, s.zoom_y = o.zoom_y;
  if (m & GL_TEXTURE_BIT) {
    s.texture_env_mode = o.texture_env_mode, s.texture = o.texture;
    glBindTexture(GL_TEXTURE_2D, s.texture);
  }
  if (m & GL_COLOR_BUFFER_BIT) {
    enable_real(GL_BLEND, r.blend);
    glBlendFuncSeparate(static_cast<GLenum>(r.blend_src_rgb), static_cast<GLenum>(r.blend_dst_rgb),
                        static_cast<GLenum>(r.blend_src_alpha), static_cast<GLenum>(r.blend_dst_alpha));
    glClearColor(r.clear_color[0], r.clear_color[1], r.clear_color[2], r.clear_color[3]);
  }
  if (m & GL_DEPTH_BUFFER_BIT) {
    enable_real(GL_DEPTH_TEST, r.depth_test);
    glDepthFunc(static_cast<GLenum>(r.depth_func));
    glDepthMask(r.depth_mask);
  }
  if (m & GL_STENCIL_BUFFER_BIT) {
    enable_real(GL_STENCIL_TEST, r.stencil_test);
    glStencilFunc(static_cast<GLenum>(r.stencil_func), r.stencil_ref, static_cast<GLuint>(r.stencil_value_mask));
    glStencilOp(static_cast<GLenum>(r.stencil_fail), static_cast<GLenum>(r.stencil_pass_depth_fail),
                static_cast<GLenum>(r.stencil_pass_depth_pass));
    glStencilMask(static_cast<GLuint>(r.stencil_writemask));
  }
}
void cglab_web_glPushClientAttrib(GLbitfield mask) {
  Context& c = context();
  Context::SavedClient saved{mask, c.client, {}};
  if (mask & GL_CLIENT_PIXEL_STORE_BIT)
    for (int i = 0; i < 8; ++i) glGetIntegerv(kPixelStore[i], &saved.pixel_store[i]);
  c.client_stack.push_back(saved);
}
void cglab_web_glPopClientAttrib() {
  Context& c = context();
  if (c.client_stack.empty()) return;
  const auto saved = c.client_stack.back();
  c.client_stack.pop_back();
  if (saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT) c.client = saved.client;
  if (saved.mask & GL_CLIENT_PIXEL_STORE_BIT)
    for (int i = 0; i < 8; ++i) glPixelStorei(kPixelStore[i], saved.pixel_store[i]);
}

// --- display lists: the draws they hold, as vertices, and the state calls between them ------------
GLuint cglab_web_glGenLists(GLsizei range) {
  Context& c = context();
  const GLuint first = c.next_list;
  c.next_list += static_cast<GLuint>(range);
  return first;
}
void cglab_web_glNewList(GLuint list, GLenum mode) {
  Context& c = context();
  c.lists[list].clear();
  c.compiling = list, c.compile_mode = mode;
  c.current_at_new_list = c.state.current;
}
void cglab_web_glEndList() {
  Context& c = context();
  if (c.compiling && c.compile_mode == GL_COMPILE) c.state.current = c.current_at_new_list;
  c.compiling = 0;
}
void cglab_web_glCallList(GLuint list) {
  CGLAB_RECORDED(cglab_web_glCallList(list));
  Context& c = context();
  const auto found = c.lists.find(list);
  if (found == c.lists.end()) return;
  const std::vector<Batch>& entries = found->second;
  ++c.replaying;
  for (const Batch& b : entries) {
    if (b.call)
      b.call();
    else
      draw_vertices(b.mode, b.vertices, b.attributes);
  }
  --c.replaying;
}
void cglab_web_glDeleteLists(GLuint list, GLsizei range) {
  for (GLsizei i = 0; i < range; ++i) context().lists.erase(list + static_cast<GLuint>(i));
}

// --- pixels ---------------------------------------------------------------------------------------
void cglab_web_glWindowPos2i(GLint x, GLint y) {
  CGLAB_RECORDED(cglab_web_glWindowPos2i(x, y));
  context().state.raster_x = x, context().state.raster_y = y;
}
// An object-space point's raster position: through the modelview and the projection, then the
// viewport (the flight lab's stencil view sets it under glOrtho).
void cglab_web_glRasterPos2i(GLint x, GLint y) {
  CGLAB_RECORDED(cglab_web_glRasterPos2i(x, y));
  Context& c = context();
  const Vec4d clip =
      c.projection.back() * (c.modelview.back() * Vec4d{static_cast<double>(x), static_cast<double>(y), 0, 1});
  if (!(clip.w != 0)) return;
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  c.state.raster_x = static_cast<int>(std::lround(viewport[0] + (clip.x / clip.w + 1) * 0.5 * viewport[2]));
  c.state.raster_y = static_cast<int>(std::lround(viewport[1] + (clip.y / clip.w + 1) * 0.5 * viewport[3]));
}
void cglab_web_glPixelZoom(GLfloat x, GLfloat y) {
  CGLAB_RECORDED(cglab_web_glPixelZoom(x, y));
  context().state.zoom_x = x, context().state.zoom_y = y;
}

// A textured quad covering exactly the pixels glDrawPixels would write: nearest texels at the
// raster position, width·zoom by height·zoom window pixels, at window depth 0.
void cglab_web_glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  Context& c = context();
  if (width <= 0 || height <= 0) return;
  ensure_objects();
  glBindTexture(GL_TEXTURE_2D, c.pixel_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), width, height, 0, format, type, pixels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  int vw = 1, vh = 1;
  viewport_size(vw, vh);
  const float x0 = static_cast<float>(c.state.raster_x), y0 = static_cast<float>(c.state.raster_y);
  const float x1 = x0 + static_cast<float>(width) * c.state.zoom_x,
              y1 = y0 + static_cast<float>(height) * c.state.zoom_y;
  FixedFunctionInputs inputs;
  inputs.projection = ortho(0.0f, static_cast<float>(vw), 0.0f, static_cast<float>(vh), -1.0f, 1.0f);
  inputs.texture = TextureMode::kReplaceColor;
  use_fixed_function_program(inputs);
  std::vector<Vertex> quad(6);
  const float corners[6][4] = {{x0, y0, 0, 0}, {x1, y0, 1, 0}, {x1, y1, 1, 1},
                               {x0, y0, 0, 0}, {x1, y1, 1, 1}, {x0, y1, 0, 1}};
  for (int i = 0; i < 6; ++i) {
    quad[static_cast<std::size_t>(i)].position = {corners[i][0], corners[i][1], 1, 1};  // eye z 1: window depth 0
    quad[static_cast<std::size_t>(i)].texcoord = {corners[i][2], corners[i][3]};
  }
  submit(GL_TRIANGLES, quad, kHasTexCoord);
  glBindTexture(GL_TEXTURE_2D, c.state.texture);
}

// WebGL reads RGBA only (GL_RGB is implementation-dependent): read that, then pack as asked.
void cglab_web_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void* pixels) {
  if (format == GL_DEPTH_COMPONENT) {
    // WebGL reads no depth: depth_readback.cpp encodes it into colour and reads that. Where even
    // that fails (no depth buffer) every pixel reads as the far plane.
    std::vector<std::uint32_t> z24;
    const bool read = width > 0 && height > 0 && read_depth24(x, y, width, height, z24);
    GLint alignment = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    const std::size_t w = static_cast<std::size_t>(std::max(width, 0)),
                      h = static_cast<std::size_t>(std::max(height, 0));
    const std::size_t size = type == GL_FLOAT || type == GL_UNSIGNED_INT ? 4 : 2;
    const std::size_t a = static_cast<std::size_t>(std::max(alignment, 1));
    const std::size_t row = (w * size + a - 1) / a * a;
    auto* out = static_cast<unsigned char*>(pixels);
    for (std::size_t j = 0; j < h; ++j)
      for (std::size_t i = 0; i < w; ++i) {
        const std::uint32_t z = read ? z24[j * w + i] : 0xFFFFFFu;
        unsigned char* at = out + j * row + i * size;
        if (type == GL_FLOAT) {
          const float f = static_cast<float>(z) / 16777215.0f;
          std::memcpy(at, &f, 4);
        } else if (type == GL_UNSIGNED_INT) {
          const std::uint32_t u = (z << 8) | (z >> 16);  // 24 bits scaled to 32, as GL converts
          std::memcpy(at, &u, 4);
        } else {
          const std::uint16_t u = static_cast<std::uint16_t>(z >> 8);
          std::memcpy(at, &u, 2);
        }
      }
    return;
  }
  if (format != GL_RGB || type != GL_UNSIGNED_BYTE) {
    glReadPixels(x, y, width, height, format, type, pixels);
    return;
  }
  std::vector<unsigned char> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  GLint alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glPixelStorei(GL_PACK_ALIGNMENT, alignment);
  const std::size_t row = (static_cast<std::size_t>(width) * 3 + static_cast<std::size_t>(alignment) - 1) /
                          static_cast<std::size_t>(alignment) * static_cast<std::size_t>(alignment);
  auto* out = static_cast<unsigned char*>(pixels);
  for (GLsizei j = 0; j < height; ++j)
    for (GLsizei i = 0; i < width; ++i)
      for (int k = 0; k < 3; ++k)
        out[static_cast<std::size_t>(j) * row + static_cast<std::size_t>(i) * 3 + static_cast<std::size_t>(k)] =
            rgba[(static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)) * 4 +
                 static_cast<std::size_t>(k)];
}

// --- textures: the binding and whether a texture has alpha (for GL_REPLACE) ------------------------
void cglab_web_glBindTexture(GLenum target, GLuint texture) {
  CGLAB_RECORDED(cglab_web_glBindTexture(target, texture));
  if (target == GL_TEXTURE_2D) context().state.texture = texture;
  glBindTexture(target, texture);
}
void cglab_web_glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,
                            GLint border, GLenum format, GLenum type, const void* pixels) {
  if (target == GL_TEXTURE_2D && level == 0)
    context().texture_has_alpha[context().state.texture] =
        format == GL_RGBA || format == GL_LUMINANCE_ALPHA || format == GL_ALPHA;
  glTexImage2D(target, level, internal_format, width, height, border, format, type, pixels);
}

void cglab_web_glDepthRange(GLdouble n, GLdouble f) {
  CGLAB_RECORDED(cglab_web_glDepthRange(n, f));
  glDepthRangef(static_cast<float>(n), static_cast<float>(f));
}
// Debug groups are for apitrace and RenderDoc on the desktop; WebGL has none.
void cglab_web_glPushDebugGroup(GLenum, GLuint, GLsizei, const GLchar*) {}
void cglab_web_glPopDebugGroup() {}

// WebGL has no line stipple: the ray-casting lab's stippled lines are drawn solid in the page. GL's
// own name (not renamed in legacy_gl.h), so the views link unchanged.
void glLineStipple(GLint, GLushort) {}
