// glReadPixels(GL_DEPTH_COMPONENT) in the browser (legacy_gl.h). WebGL 2 reads colour only, so the
// depth is taken in three steps: the bound framebuffer's depth is blitted into a depth texture of
// ours (DEPTH24_STENCIL8, the format of the canvas's and the headless context's depth and stencil),
// a full-screen triangle writes each depth texel's 24 bits into the R, G and B bytes of a colour
// texture, and those bytes are read back and reassembled. The particles' CPU splat layer
// (splat/splat_layer.h) tests its fragments against this depth, so splats behind an obstacle are
// hidden as in the window. Every WebGL binding and switch this touches is put back as it was.
#define CGLAB_WEB_GL_IMPLEMENTATION
#include "gl/web/legacy_gl_state.h"

namespace cglab::gl::web::detail {

namespace {

const char* const kEncodeVertex = R"(#version 300 es
void main() {
  // One triangle over the whole target: (-1,-1), (3,-1), (-1,3).
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* const kEncodeFragment = R"(#version 300 es
precision highp float;
precision highp int;
uniform highp sampler2D u_depth;
out vec4 fragment;
void main() {
  float d = texelFetch(u_depth, ivec2(gl_FragCoord.xy), 0).r;
  // min: 16777215.0 + 0.5 rounds to 2^24 in single precision
  uint z = min(uint(clamp(d, 0.0, 1.0) * 16777215.0 + 0.5), 16777215u);
  fragment = vec4(float(z >> 16u), float((z >> 8u) & 255u), float(z & 255u), 255.0) / 255.0;
}
)";

struct DepthReader {
  GLuint program = 0, depth_texture = 0, color_texture = 0, depth_framebuffer = 0, color_framebuffer = 0;
  GLuint vertex_array = 0;
  int width = 0, height = 0;
};

DepthReader& reader(int width, int height) {
  static DepthReader r;
  if (!r.program) {
    r.program = link_program(kEncodeVertex, kEncodeFragment, "depth read-back program");
    glGenTextures(1, &r.depth_texture);
    glGenTextures(1, &r.color_texture);
    glGenFramebuffers(1, &r.depth_framebuffer);
    glGenFramebuffers(1, &r.color_framebuffer);
    glGenVertexArrays(1, &r.vertex_array);
  }
  if (r.width != width || r.height != height) {
    r.width = width, r.height = height;
    glBindTexture(GL_TEXTURE_2D, r.depth_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, width, height, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.depth_framebuffer);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, r.depth_texture, 0);
    glBindTexture(GL_TEXTURE_2D, r.color_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.color_framebuffer);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, r.color_texture, 0);
  }
  return r;
}

}  // namespace

bool read_depth24(GLint x, GLint y, GLsizei width, GLsizei height, std::vector<std::uint32_t>& depth) {
  GLint read_framebuffer = 0, draw_framebuffer = 0, program = 0, texture = 0, active_texture = 0, vertex_array = 0;
  GLint viewport[4] = {};
  GLboolean color_mask[4] = {};
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glGetBooleanv(GL_COLOR_WRITEMASK, color_mask);
  const RealState saved = read_real_state(GL_ENABLE_BIT);  // the enables this function changes
  const bool dither = glIsEnabled(GL_DITHER), polygon_offset = glIsEnabled(GL_POLYGON_OFFSET_FILL);

  DepthReader& r = reader(width, height);
  // 1. The depth (and stencil: a blit moves the packed pair) of the region into our texture.
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.depth_framebuffer);
  glDisable(GL_SCISSOR_TEST);
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }  // an earlier call's error is not the blit's
  glBlitFramebuffer(x, y, x + width, y + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
                    GL_NEAREST);
  const bool blitted = glGetError() == GL_NO_ERROR;
  std::vector<unsigned char> rgba;
  if (blitted) {
    // 2. Each texel's 24 bits into R, G, B.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, r.color_framebuffer);
    glViewport(0, 0, width, height);
    for (const GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_BLEND, GL_CULL_FACE, GL_DITHER, GL_POLYGON_OFFSET_FILL})
      glDisable(cap);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUseProgram(r.program);
    glUniform1i(glGetUniformLocation(r.program, "u_depth"), 0);
    glBindTexture(GL_TEXTURE_2D, r.depth_texture);
    glBindVertexArray(r.vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // 3. Read back.
    rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    GLint alignment = 4, row_length = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, r.color_framebuffer);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
  }

  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  glColorMask(color_mask[0], color_mask[1], color_mask[2], color_mask[3]);
  glUseProgram(static_cast<GLuint>(program));
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
  glActiveTexture(static_cast<GLenum>(active_texture));
  glBindVertexArray(static_cast<GLuint>(vertex_array));
  enable_real(GL_DEPTH_TEST, saved.depth_test), enable_real(GL_STENCIL_TEST, saved.stencil_test);
  enable_real(GL_BLEND, saved.blend), enable_real(GL_CULL_FACE, saved.cull_face);
  enable_real(GL_SCISSOR_TEST, saved.scissor_test), enable_real(GL_DITHER, dither);
  enable_real(GL_POLYGON_OFFSET_FILL, polygon_offset);
  if (!blitted) return false;
  depth.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < depth.size(); ++i)
    depth[i] = (std::uint32_t{rgba[4 * i]} << 16) | (std::uint32_t{rgba[4 * i + 1]} << 8) | rgba[4 * i + 2];
  return true;
}

}  // namespace cglab::gl::web::detail
