// Internal to the browser's legacy-GL shim (legacy_gl.cpp, legacy_gl_state.cpp): the state legacy
// GL keeps that WebGL does not, and the helpers that turn arrays, immediate mode and display lists
// into whole vertices for the fixed-function program. Include only after
// `#define CGLAB_WEB_GL_IMPLEMENTATION`, so that gl* names here are WebGL's own.
#pragma once

#ifndef CGLAB_WEB_GL_IMPLEMENTATION
#error "legacy_gl_state.h is the shim's own: define CGLAB_WEB_GL_IMPLEMENTATION first"
#endif
#include "gl/web/legacy_gl.h"

#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <vector>

#include "core/math/mat.h"
#include "gl/web/fixed_function_program.h"

namespace cglab::gl::web::detail {

constexpr double kDegrees = 3.14159265358979323846 / 180.0;

// One vertex with every attribute, as the program reads it.
struct Vertex {
  Vec4f position{0, 0, 0, 1};
  Vec4f color{1, 1, 1, 1};
  Vec3f normal{0, 0, 1};
  Vec2f texcoord{0, 0};
};
// Which attributes came with the vertices; the others take the current value at draw time (a
// display list of bare positions drawn in the colour set just before glCallList).
enum AttributeBits : unsigned { kHasColor = 1, kHasNormal = 2, kHasTexCoord = 4 };

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  GLuint buffer = 0;  // the GL_ARRAY_BUFFER bound at the glXxxPointer call
};
struct ClientState {
  ClientArray vertex, normal, color, texcoord;
};

// Real WebGL state the attribute stacks save.
struct RealState {
  bool depth_test, cull_face, blend, stencil_test, scissor_test;
  GLint blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha, depth_func;
  GLboolean depth_mask;
  GLint stencil_func, stencil_ref, stencil_value_mask, stencil_fail, stencil_pass_depth_fail, stencil_pass_depth_pass,
      stencil_writemask;
  GLfloat clear_color[4];
};

struct State {
  // GL_ENABLE_BIT (our part)
  bool lighting = false, texture_2d = false, color_material = false, normalize = false, rescale_normal = false;
  bool clip_plane0 = false;
  // GL_TRANSFORM_BIT (our part): GL_CLIP_PLANE0 in eye coordinates
  Vec4f clip_plane0_eye{0, 0, 0, 0};
  // GL_CURRENT_BIT
  Vertex current;
  // GL_LIGHTING_BIT
  Light lights[kLights];
  Material material;
  Vec4f scene_ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false, separate_specular = false;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  bool flat = false;  // glShadeModel(GL_FLAT): each primitive in its provoking vertex's colour
  // GL_LINE_BIT, GL_POINT_BIT
  float line_width = 1, point_size = 1;
  // GL_TEXTURE_BIT
  GLint texture_env_mode = GL_MODULATE;
  GLuint texture = 0;
  // GL_PIXEL_MODE_BIT / GL_CURRENT_BIT (raster position)
  float zoom_x = 1, zoom_y = 1;
  int raster_x = 0, raster_y = 0;
};

// One entry of a display list: a draw (its vertices), or a state call recorded while the list was
// compiled (glColor, glTranslate, glEnable, glMaterial …), run again at each glCallList.
struct Batch {
  GLenum mode = GL_TRIANGLES;
  std::vector<Vertex> vertices;
  unsigned attributes = 0;
  std::function<void()> call;  // set: a state call, and the draw fields are unused
};

struct Context {
  State state;
  ClientState client;
  std::vector<Mat4d> modelview{Mat4d::identity()}, projection{Mat4d::identity()}, texture_matrix{Mat4d::identity()};
  GLenum matrix_mode = GL_MODELVIEW;
  struct SavedAttrib {
    GLbitfield mask;
    State state;
    RealState real;
  };
  std::vector<SavedAttrib> attrib_stack;
  struct SavedClient {
    GLbitfield mask;
    ClientState client;
    GLint pixel_store[8];
  };
  std::vector<SavedClient> client_stack;
  // immediate mode
  bool in_begin = false;
  GLenum begin_mode = GL_TRIANGLES;
  std::vector<Vertex> immediate;
  // display lists
  std::map<GLuint, std::vector<Batch>> lists;
  GLuint next_list = 1, compiling = 0;
  GLenum compile_mode = GL_COMPILE;
  int replaying = 0;           // > 0 while glCallList runs a list's entries: they are not recorded again
  Vertex current_at_new_list;  // GL_COMPILE leaves the current colour, normal, texcoord as they were
  // buffer objects' contents, mirrored so client arrays may point into them
  GLuint array_buffer = 0;
  std::map<GLuint, std::vector<unsigned char>> buffers;
  std::map<GLuint, bool> texture_has_alpha;
  // WebGL objects of our own
  GLuint vertex_array = 0, stream = 0, pixel_texture = 0;
};

Context& context();
// The stack glMatrixMode chose, and its top.
std::vector<Mat4d>& matrix_stack();
inline Mat4d& current_matrix() { return matrix_stack().back(); }
inline void multiply(const Mat4d& m) { current_matrix() = current_matrix() * m; }
inline Vec4f rgba(const GLfloat* v) { return {v[0], v[1], v[2], v[3]}; }

std::size_t type_size(GLenum type);
// Element `index` of an array as up to four floats; colours of integer type are normalised.
void fetch(const ClientArray& a, std::size_t index, float* out, bool normalized);
Vertex array_vertex(std::size_t index);
unsigned array_attributes();
GLenum to_webgl(GLenum mode, std::vector<Vertex>& v, bool lines_as_pairs, bool flat = false);
void widen_lines(std::vector<Vertex>& v, float width, const Mat4d& mvp, int viewport_width, int viewport_height);
void viewport_size(int& width, int& height);
FixedFunctionInputs program_inputs();
void ensure_objects();
void submit(GLenum mode, const std::vector<Vertex>& v, unsigned attributes);
void draw_vertices(GLenum mode, std::vector<Vertex> v, unsigned attributes);
template <typename Index> std::vector<Vertex> gather_indexed(GLsizei count, const void* indices) {
  std::vector<Vertex> v;
  v.reserve(static_cast<std::size_t>(count));
  const unsigned char* bytes = static_cast<const unsigned char*>(indices);
  for (GLsizei i = 0; i < count; ++i) {
    Index k;
    std::memcpy(&k, bytes + sizeof(Index) * static_cast<std::size_t>(i), sizeof(Index));
    v.push_back(array_vertex(k));
  }
  return v;
}

// While a display list is compiled (and not while one is being called), `call` is recorded into
// it; returns true when the caller must not run it now (GL_COMPILE; GL_COMPILE_AND_EXECUTE runs it).
bool recorded(std::function<void()> call);
inline bool compiling_list() { return context().compiling != 0 && context().replaying == 0; }
// The depth of the bound read framebuffer's region as 24-bit values, rows bottom-up
// (depth_readback.cpp); false when it cannot be read (no depth buffer of that format).
bool read_depth24(GLint x, GLint y, GLsizei width, GLsizei height, std::vector<std::uint32_t>& depth);

bool is_real_cap(GLenum cap);
void set_cap(GLenum cap, bool on);
// The real GL state that glPopAttrib restores for `mask` (the rest left zero).
RealState read_real_state(GLbitfield mask);
inline void enable_real(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }

constexpr GLenum kPixelStore[8] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS,
                                   GL_UNPACK_SKIP_ROWS, GL_PACK_ALIGNMENT,    GL_PACK_ROW_LENGTH,
                                   GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS};

}  // namespace cglab::gl::web::detail
