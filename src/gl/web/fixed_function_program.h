// The browser's fixed-function pipeline as one GLSL ES 3.00 program: per-vertex
// (Gouraud) lighting with GL 1.x's equation — emission, scene ambient, per light ambient, diffuse
// and Blinn-Phong specular with point-light attenuation and spots, local or infinite viewer,
// separate specular colour, GL_COLOR_MATERIAL — then GL_MODULATE / GL_REPLACE texturing, and one
// user clip plane (WebGL has no clip distances: the plane's value is interpolated and the
// fragments behind it are discarded, the same set as clipping the primitive). The
// legacy-GL shims (legacy_gl.cpp) fill its uniforms from the state the labs set.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include "core/math/mat.h"

namespace cglab::gl::web {

inline constexpr int kLights = 4;  // GL_LIGHT0 … GL_LIGHT3 (the labs use GL_LIGHT0)
enum Attribute : GLuint { kPosition = 0, kColor = 1, kNormal = 2, kTexCoord = 3 };
enum class TextureMode : int { kNone = 0, kModulate = 1, kReplace = 2, kReplaceColor = 3 };

struct Light {
  bool enabled = false;
  Vec4f ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
  Vec4f eye_position{0, 0, 1, 0};  // GL_POSITION, already times the modelview of its glLightfv
  Vec3f attenuation{1, 0, 0};      // constant, linear, quadratic
  Vec3f eye_spot_direction{0, 0, -1};
  float spot_exponent = 0, spot_cutoff = 180;
};

struct Material {
  Vec4f ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  float shininess = 0;
};

// Everything the program reads for one draw.
struct FixedFunctionInputs {
  Mat4f modelview = Mat4f::identity(), projection = Mat4f::identity();
  bool lighting = false, color_material = false, local_viewer = false, separate_specular = false;
  int normal_mode = 0;  // 0: as given, 1: GL_RESCALE_NORMAL, 2: GL_NORMALIZE
  Vec4f scene_ambient{0.2f, 0.2f, 0.2f, 1};
  Material material;
  const Light* lights = nullptr;  // kLights of them
  TextureMode texture = TextureMode::kNone;
  bool texture_has_alpha = true;  // GL_REPLACE keeps the fragment's alpha for RGB / luminance textures
  float point_size = 1;
  bool flat = false;             // GL_FLAT: the provoking (last) vertex's colours for the whole primitive
  bool clip = false;             // GL_CLIP_PLANE0: keep fragments with clip_plane · eye ≥ 0
  Vec4f clip_plane{0, 0, 0, 1};  // in eye coordinates
};

// One shader stage compiled (a context is current); throws cglab::Error with the log, naming `what`.
GLuint compile_shader(GLenum type, const char* source, const char* what);
// A program of the two stages, linked; throws cglab::Error naming `what` when it does not link.
GLuint link_program(const char* vertex_source, const char* fragment_source, const char* what);

// Compiles the program on first use (a context is current) and makes it current with `inputs`.
void use_fixed_function_program(const FixedFunctionInputs& inputs);

}  // namespace cglab::gl::web
