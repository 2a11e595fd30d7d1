// See legacy_gl_state.h: the shim's state and its vertex pipeline — client arrays (and buffer
// objects, whose contents are mirrored here), immediate mode and display lists become whole
// vertices; quads become triangles, wide lines screen-space quads; then one WebGL draw.
#define CGLAB_WEB_GL_IMPLEMENTATION
#include "gl/web/legacy_gl_state.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace cglab::gl::web::detail {

Context& context() {
  static Context c;
  return c;
}

std::vector<Mat4d>& matrix_stack() {
  Context& c = context();
  return c.matrix_mode == GL_PROJECTION ? c.projection : (c.matrix_mode == GL_TEXTURE ? c.texture_matrix : c.modelview);
}

// --- turning arrays into vertices ---------------------------------------------------------------

std::size_t type_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_DOUBLE:
      return 8;
    default:
      return 4;
  }
}

// Element `index` of an array as up to four floats; colours of integer type are normalised.
void fetch(const ClientArray& a, std::size_t index, float* out, bool normalized) {
  const unsigned char* base = static_cast<const unsigned char*>(a.pointer);
  if (a.buffer) {
    auto& data = context().buffers[a.buffer];
    base = data.data() + reinterpret_cast<std::uintptr_t>(a.pointer);
  }
  const std::size_t stride =
      a.stride ? static_cast<std::size_t>(a.stride) : type_size(a.type) * static_cast<std::size_t>(a.size);
  const unsigned char* p = base + stride * index;
  for (int i = 0; i < a.size; ++i) {
    float v = 0;
    switch (a.type) {
      case GL_FLOAT: {
        float f;
        std::memcpy(&f, p + 4 * i, 4);
        v = f;
        break;
      }
      case GL_DOUBLE: {
        double d;
        std::memcpy(&d, p + 8 * i, 8);
        v = static_cast<float>(d);
        break;
      }
      case GL_UNSIGNED_BYTE:
        v = normalized ? p[i] / 255.0f : p[i];
        break;
      case GL_BYTE:
        v = normalized ? static_cast<std::int8_t>(p[i]) / 127.0f : static_cast<std::int8_t>(p[i]);
        break;
      case GL_UNSIGNED_SHORT: {
        std::uint16_t s;
        std::memcpy(&s, p + 2 * i, 2);
        v = normalized ? s / 65535.0f : s;
        break;
      }
      case GL_SHORT: {
        std::int16_t s;
        std::memcpy(&s, p + 2 * i, 2);
        v = normalized ? s / 32767.0f : s;
        break;
      }
      case GL_INT: {
        std::int32_t s;
        std::memcpy(&s, p + 4 * i, 4);
        v = static_cast<float>(s);
        break;
      }
      default: {
        std::uint32_t s;
        std::memcpy(&s, p + 4 * i, 4);
        v = static_cast<float>(s);
        break;
      }
    }
    out[i] = v;
  }
}

Vertex array_vertex(std::size_t index) {
  const Context& c = context();
  Vertex v = c.state.current;
  float f[4] = {0, 0, 0, 1};
  fetch(c.client.vertex, index, f, false);
  v.position = {f[0], f[1], c.client.vertex.size > 2 ? f[2] : 0.0f, c.client.vertex.size > 3 ? f[3] : 1.0f};
  if (c.client.color.enabled) {
    float k[4] = {0, 0, 0, 1};
    fetch(c.client.color, index, k, true);
    v.color = {k[0], k[1], k[2], k[3]};
  }
  if (c.client.normal.enabled) {
    float n[4] = {};
    ClientArray normals = c.client.normal;
    normals.size = 3;
    fetch(normals, index, n, true);
    v.normal = {n[0], n[1], n[2]};
  }
  if (c.client.texcoord.enabled) {
    float t[4] = {};
    fetch(c.client.texcoord, index, t, false);
    v.texcoord = {t[0], t[1]};
  }
  return v;
}

unsigned array_attributes() {
  const ClientState& c = context().client;
  return (c.color.enabled ? kHasColor : 0u) | (c.normal.enabled ? kHasNormal : 0u) |
         (c.texcoord.enabled ? kHasTexCoord : 0u);
}

// --- primitives WebGL lacks ---------------------------------------------------------------------

// GL_QUADS → triangles, GL_QUAD_STRIP → a triangle strip (same vertex order), GL_POLYGON → a fan;
// line strips and loops → separate lines when they are to be widened. Flat shading takes each
// primitive's colour from GL's provoking vertex, WebGL's from the last vertex of each triangle:
// the last of a quad (4i+4), of a strip's quad (2i+2) and the first of a polygon (GL 2.1, table
// 2.12), so under GL_FLAT quads, quad strips and polygons become triangles that end on it.
GLenum to_webgl(GLenum mode, std::vector<Vertex>& v, bool lines_as_pairs, bool flat) {
  const auto triangles = [&v](std::initializer_list<std::size_t> pattern, std::size_t step, std::size_t size) {
    std::vector<Vertex> out;
    for (std::size_t q = 0; q + size <= v.size(); q += step)
      for (const std::size_t k : pattern) out.push_back(v[q + k]);
    v.swap(out);
    return GLenum(GL_TRIANGLES);
  };
  if (mode == GL_QUADS) return flat ? triangles({1, 2, 3, 0, 1, 3}, 4, 4) : triangles({0, 1, 2, 0, 2, 3}, 4, 4);
  if (mode == GL_QUAD_STRIP) return flat ? triangles({0, 1, 3, 2, 0, 3}, 2, 4) : GLenum(GL_TRIANGLE_STRIP);
  if (mode == GL_POLYGON) {
    if (!flat) return GL_TRIANGLE_FAN;
    std::vector<Vertex> out;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) out.push_back(v[i]), out.push_back(v[i + 1]), out.push_back(v[0]);
    v.swap(out);
    return GL_TRIANGLES;
  }
  if (lines_as_pairs && (mode == GL_LINE_STRIP || mode == GL_LINE_LOOP) && v.size() >= 2) {
    std::vector<Vertex> out;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) out.push_back(v[i]), out.push_back(v[i + 1]);
    if (mode == GL_LINE_LOOP) out.push_back(v.back()), out.push_back(v.front());
    v.swap(out);
    return GL_LINES;
  }
  return mode;
}

bool is_line(GLenum mode) { return mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP; }

// WebGL draws lines one pixel wide only: a wider line becomes a quad `width` pixels across in
// window space, made in clip space (so the program then runs with identity matrices).
void widen_lines(std::vector<Vertex>& v, float width, const Mat4d& mvp, int viewport_width, int viewport_height) {
  std::vector<Vertex> out;
  out.reserve(v.size() * 3);
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
    Vertex a = v[i], b = v[i + 1];
    const Vec4d pa = mvp * Vec4d(a.position.x, a.position.y, a.position.z, a.position.w);
    const Vec4d pb = mvp * Vec4d(b.position.x, b.position.y, b.position.z, b.position.w);
    if (pa.w <= 0 || pb.w <= 0) continue;  // behind the eye: not worth clipping for overlays
    const double ax = pa.x / pa.w * viewport_width / 2, ay = pa.y / pa.w * viewport_height / 2;
    const double bx = pb.x / pb.w * viewport_width / 2, by = pb.y / pb.w * viewport_height / 2;
    // GL's (and Mesa's) non-antialiased wide line: the segment moved by half the width along
    // the minor axis — vertically for an x-major line, horizontally otherwise (NDC offsets).
    const bool x_major = std::abs(bx - ax) >= std::abs(by - ay);
    if (ax == bx && ay == by) continue;
    const double ox = x_major ? 0.0 : double(width) / viewport_width,
                 oy = x_major ? double(width) / viewport_height : 0.0;
    auto at = [](const Vertex& base, const Vec4d& p, double sx, double sy) {
      Vertex r = base;
      r.position = Vec4f(static_cast<float>(p.x + sx * p.w), static_cast<float>(p.y + sy * p.w),
                         static_cast<float>(p.z), static_cast<float>(p.w));
      return r;
    };
    const Vertex a0 = at(a, pa, ox, oy), a1 = at(a, pa, -ox, -oy), b0 = at(b, pb, ox, oy), b1 = at(b, pb, -ox, -oy);
    for (const Vertex* q : {&a0, &a1, &b1, &a0, &b1, &b0}) out.push_back(*q);
  }
  v.swap(out);
}

void viewport_size(int& width, int& height) {
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  width = viewport[2] > 0 ? viewport[2] : 1, height = viewport[3] > 0 ? viewport[3] : 1;
}

FixedFunctionInputs program_inputs() {
  const Context& c = context();
  const State& s = c.state;
  FixedFunctionInputs in;
  in.modelview = c.modelview.back().cast<float>();
  in.projection = c.projection.back().cast<float>();
  in.lighting = s.lighting;
  in.color_material = s.color_material && (s.color_material_mode == GL_AMBIENT_AND_DIFFUSE);
  in.local_viewer = s.local_viewer, in.separate_specular = s.separate_specular;
  in.normal_mode = s.normalize ? 2 : (s.rescale_normal ? 1 : 0);
  in.scene_ambient = s.scene_ambient;
  in.material = s.material;
  if (s.color_material && s.color_material_mode == GL_DIFFUSE) in.material.diffuse = s.current.color;
  in.lights = s.lights;
  if (s.texture_2d && s.texture) {
    in.texture = s.texture_env_mode == GL_REPLACE ? TextureMode::kReplace : TextureMode::kModulate;
    const auto alpha = c.texture_has_alpha.find(s.texture);
    in.texture_has_alpha = alpha == c.texture_has_alpha.end() || alpha->second;
  }
  in.point_size = s.point_size;
  in.flat = s.flat;
  in.clip = s.clip_plane0;
  in.clip_plane = s.clip_plane0_eye;
  return in;
}

void ensure_objects() {
  Context& c = context();
  if (c.vertex_array) return;
  glGenVertexArrays(1, &c.vertex_array);
  glGenBuffers(1, &c.stream);
  glGenTextures(1, &c.pixel_texture);
}

// Uploads and draws plain vertices with the program already in use; attributes not in
// `attributes` take the current values.
void submit(GLenum mode, const std::vector<Vertex>& v, unsigned attributes) {
  if (v.empty()) return;
  Context& c = context();
  ensure_objects();
  glBindVertexArray(c.vertex_array);
  glBindBuffer(GL_ARRAY_BUFFER, c.stream);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
  const auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  glEnableVertexAttribArray(kPosition);
  glVertexAttribPointer(kPosition, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), offset(offsetof(Vertex, position)));
  const Vertex& now = c.state.current;
  const auto attribute = [&](GLuint location, bool given, int size, std::size_t at, const float* value) {
    if (given) {
      glEnableVertexAttribArray(location);
      glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), offset(at));
    } else {
      glDisableVertexAttribArray(location);
      glVertexAttrib4f(location, value[0], size > 1 ? value[1] : 0.f, size > 2 ? value[2] : 0.f,
                       size > 3 ? value[3] : 1.f);
    }
  };
  attribute(kColor, attributes & kHasColor, 4, offsetof(Vertex, color), &now.color.x);
  attribute(kNormal, attributes & kHasNormal, 3, offsetof(Vertex, normal), &now.normal.x);
  attribute(kTexCoord, attributes & kHasTexCoord, 2, offsetof(Vertex, texcoord), &now.texcoord.x);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, c.array_buffer);
  glUseProgram(0);
}

bool recorded(std::function<void()> call) {
  Context& c = context();
  if (!c.compiling || c.replaying) return false;
  Batch entry;
  entry.call = std::move(call);
  c.lists[c.compiling].push_back(std::move(entry));
  return c.compile_mode == GL_COMPILE;
}

void draw_vertices(GLenum mode, std::vector<Vertex> v, unsigned attributes) {
  Context& c = context();
  if (c.compiling && !c.replaying) {
    c.lists[c.compiling].push_back({mode, v, attributes, {}});
    if (c.compile_mode == GL_COMPILE) return;
  }
  const bool wide = is_line(mode) && c.state.line_width > 1.5f;
  const GLenum webgl_mode = to_webgl(mode, v, wide, c.state.flat);
  FixedFunctionInputs inputs = program_inputs();
  if (wide) {
    int w = 1, h = 1;
    viewport_size(w, h);
    widen_lines(v, c.state.line_width, c.projection.back() * c.modelview.back(), w, h);
    inputs.modelview = inputs.projection = Mat4f::identity();
    inputs.lighting = false;
    use_fixed_function_program(inputs);
    submit(GL_TRIANGLES, v, attributes);
    return;
  }
  use_fixed_function_program(inputs);
  submit(webgl_mode, v, attributes);
}

bool is_real_cap(GLenum cap) {
  switch (cap) {
    case GL_DEPTH_TEST:
    case GL_CULL_FACE:
    case GL_BLEND:
    case GL_STENCIL_TEST:
    case GL_SCISSOR_TEST:
    case GL_POLYGON_OFFSET_FILL:
    case GL_DITHER:
      return true;
    default:
      return false;
  }
}

void set_cap(GLenum cap, bool on) {
  State& s = context().state;
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kLights) {
    s.lights[cap - GL_LIGHT0].enabled = on;
    return;
  }
  switch (cap) {
    case GL_LIGHTING:
      s.lighting = on;
      return;
    case GL_TEXTURE_2D:
      s.texture_2d = on;
      return;
    case GL_COLOR_MATERIAL:
      s.color_material = on;
      return;
    case GL_NORMALIZE:
      s.normalize = on;
      return;
    case GL_RESCALE_NORMAL:
      s.rescale_normal = on;
      return;
    case GL_CLIP_PLANE0:
      s.clip_plane0 = on;
      return;
    default:
      break;
  }
  if (is_real_cap(cap)) on ? glEnable(cap) : glDisable(cap);
  // Other legacy capabilities (smoothing, alpha test …) have no WebGL counterpart: ignored.
}

RealState read_real_state(GLbitfield mask) {
  // Only what glPopAttrib restores for `mask`: each query is a call out to WebGL, most of them a
  // round trip to the browser's GPU process, and the labs push attributes many times a frame.
  RealState r{};
  if (mask & (GL_ENABLE_BIT | GL_DEPTH_BUFFER_BIT)) r.depth_test = glIsEnabled(GL_DEPTH_TEST);
  if (mask & (GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT)) r.blend = glIsEnabled(GL_BLEND);
  if (mask & (GL_ENABLE_BIT | GL_STENCIL_BUFFER_BIT)) r.stencil_test = glIsEnabled(GL_STENCIL_TEST);
  if (mask & GL_ENABLE_BIT) r.cull_face = glIsEnabled(GL_CULL_FACE), r.scissor_test = glIsEnabled(GL_SCISSOR_TEST);
  if (mask & GL_COLOR_BUFFER_BIT) {
    glGetIntegerv(GL_BLEND_SRC_RGB, &r.blend_src_rgb), glGetIntegerv(GL_BLEND_DST_RGB, &r.blend_dst_rgb);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &r.blend_src_alpha), glGetIntegerv(GL_BLEND_DST_ALPHA, &r.blend_dst_alpha);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, r.clear_color);
  }
  if (mask & GL_DEPTH_BUFFER_BIT) {
    glGetIntegerv(GL_DEPTH_FUNC, &r.depth_func);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &r.depth_mask);
  }
  if (mask & GL_STENCIL_BUFFER_BIT) {
    glGetIntegerv(GL_STENCIL_FUNC, &r.stencil_func), glGetIntegerv(GL_STENCIL_REF, &r.stencil_ref);
    glGetIntegerv(GL_STENCIL_VALUE_MASK, &r.stencil_value_mask), glGetIntegerv(GL_STENCIL_FAIL, &r.stencil_fail);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &r.stencil_pass_depth_fail),
        glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &r.stencil_pass_depth_pass);
    glGetIntegerv(GL_STENCIL_WRITEMASK, &r.stencil_writemask);
  }
  return r;
}

}  // namespace cglab::gl::web::detail
