// See fixed_function_program.h.
#include "gl/web/fixed_function_program.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace cglab::gl::web {

namespace {

const char* const kVertexShader = R"(#version 300 es
#define LIGHTS 4
layout(location = 0) in vec4 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec3 a_normal;
layout(location = 3) in vec4 a_texcoord;
uniform mat4 u_modelview, u_projection;
uniform mat3 u_normal_matrix;
uniform int u_normal_mode;
uniform float u_normal_scale;
uniform bool u_lighting, u_color_material, u_local_viewer, u_separate_specular;
uniform vec4 u_scene_ambient, u_ambient, u_diffuse, u_specular, u_emission;
uniform float u_shininess, u_point_size;
uniform bool u_light_on[LIGHTS];
uniform vec4 u_light_position[LIGHTS], u_light_ambient[LIGHTS], u_light_diffuse[LIGHTS], u_light_specular[LIGHTS];
uniform vec3 u_light_attenuation[LIGHTS], u_spot_direction[LIGHTS];
uniform float u_spot_exponent[LIGHTS], u_spot_cos_cutoff[LIGHTS];
uniform bool u_clip;
uniform vec4 u_clip_plane;
out float v_clip;
out vec4 v_primary;
out vec4 v_secondary;
flat out vec4 v_primary_flat;
flat out vec4 v_secondary_flat;
out vec2 v_texcoord;
void shaded(vec4 primary, vec4 secondary) {
  v_primary = v_primary_flat = primary;
  v_secondary = v_secondary_flat = secondary;
}
void main() {
  vec4 eye = u_modelview * a_position;
  gl_Position = u_projection * eye;
  gl_PointSize = u_point_size;
  v_clip = u_clip ? dot(u_clip_plane, eye) : 1.0;
  v_texcoord = a_texcoord.xy;
  if (!u_lighting) { shaded(a_color, vec4(0.0)); return; }
  vec3 n = u_normal_matrix * a_normal;
  if (u_normal_mode == 2) n = normalize(n);
  else if (u_normal_mode == 1) n *= u_normal_scale;
  vec4 ambient = u_color_material ? a_color : u_ambient;
  vec4 diffuse = u_color_material ? a_color : u_diffuse;
  vec3 p = eye.xyz / eye.w;
  vec3 to_viewer = u_local_viewer ? normalize(-p) : vec3(0.0, 0.0, 1.0);
  vec3 color = u_emission.rgb + ambient.rgb * u_scene_ambient.rgb;
  vec3 specular = vec3(0.0);
  for (int i = 0; i < LIGHTS; ++i) {
    if (!u_light_on[i]) continue;
    vec3 l;
    float factor = 1.0;
    if (u_light_position[i].w != 0.0) {
      vec3 d = u_light_position[i].xyz / u_light_position[i].w - p;
      float distance = length(d);
      l = d / distance;
      vec3 k = u_light_attenuation[i];
      factor = 1.0 / (k.x + k.y * distance + k.z * distance * distance);
      if (u_spot_cos_cutoff[i] >= -1.0) {
        float s = dot(-l, normalize(u_spot_direction[i]));
        factor *= s < u_spot_cos_cutoff[i] ? 0.0 : pow(max(s, 0.0), u_spot_exponent[i]);
      }
    } else {
      l = normalize(u_light_position[i].xyz);
    }
    float n_dot_l = max(dot(n, l), 0.0);
    color += factor * (ambient.rgb * u_light_ambient[i].rgb + n_dot_l * diffuse.rgb * u_light_diffuse[i].rgb);
    if (n_dot_l > 0.0) {
      float n_dot_h = max(dot(n, normalize(l + to_viewer)), 0.0);
      float f = u_shininess == 0.0 ? 1.0 : pow(n_dot_h, u_shininess);
      specular += factor * f * u_specular.rgb * u_light_specular[i].rgb;
    }
  }
  if (u_separate_specular)
    shaded(vec4(clamp(color, 0.0, 1.0), diffuse.a), vec4(clamp(specular, 0.0, 1.0), 0.0));
  else
    shaded(vec4(clamp(color + specular, 0.0, 1.0), diffuse.a), vec4(0.0));
}
)";

const char* const kFragmentShader = R"(#version 300 es
precision highp float;
uniform int u_texture_mode;
uniform bool u_texture_has_alpha;
uniform sampler2D u_texture;
uniform bool u_flat;
in vec4 v_primary;
in vec4 v_secondary;
flat in vec4 v_primary_flat;
flat in vec4 v_secondary_flat;
in vec2 v_texcoord;
in float v_clip;
out vec4 fragment;
void main() {
  if (v_clip < 0.0) discard;
  vec4 c = u_flat ? v_primary_flat : v_primary;
  vec4 secondary = u_flat ? v_secondary_flat : v_secondary;
  if (u_texture_mode == 1) {
    c *= texture(u_texture, v_texcoord);
  } else if (u_texture_mode == 2) {
    vec4 t = texture(u_texture, v_texcoord);
    c = vec4(t.rgb, u_texture_has_alpha ? t.a : c.a);
  } else if (u_texture_mode == 3) {
    c = texture(u_texture, v_texcoord);
  }
  fragment = vec4(min(c.rgb + secondary.rgb, vec3(1.0)), c.a);
}
)";

struct Program {
  GLuint id = 0;
  GLint modelview, projection, normal_matrix, normal_mode, normal_scale, lighting, color_material, local_viewer,
      separate_specular, scene_ambient, ambient, diffuse, specular, emission, shininess, point_size, texture_mode,
      texture_has_alpha, texture, flat, clip, clip_plane;
  GLint light_on[kLights], light_position[kLights], light_ambient[kLights], light_diffuse[kLights],
      light_specular[kLights], light_attenuation[kLights], spot_direction[kLights], spot_exponent[kLights],
      spot_cos_cutoff[kLights];
};

GLint element(GLuint program, const char* name, int i) {
  return glGetUniformLocation(program, (std::string(name) + "[" + std::to_string(i) + "]").c_str());
}

Program build() {
  Program p;
  p.id = link_program(kVertexShader, kFragmentShader, "fixed-function program");
  const auto at = [&](const char* name) { return glGetUniformLocation(p.id, name); };
  p.modelview = at("u_modelview"), p.projection = at("u_projection"), p.normal_matrix = at("u_normal_matrix");
  p.normal_mode = at("u_normal_mode"), p.normal_scale = at("u_normal_scale"), p.lighting = at("u_lighting");
  p.color_material = at("u_color_material"), p.local_viewer = at("u_local_viewer"),
  p.separate_specular = at("u_separate_specular");
  p.scene_ambient = at("u_scene_ambient"), p.ambient = at("u_ambient"), p.diffuse = at("u_diffuse"),
  p.specular = at("u_specular");
  p.emission = at("u_emission"), p.shininess = at("u_shininess"), p.point_size = at("u_point_size");
  p.texture_mode = at("u_texture_mode"), p.texture_has_alpha = at("u_texture_has_alpha"), p.texture = at("u_texture");
  p.clip = at("u_clip"), p.clip_plane = at("u_clip_plane"), p.flat = at("u_flat");
  for (int i = 0; i < kLights; ++i) {
    p.light_on[i] = element(p.id, "u_light_on", i), p.light_position[i] = element(p.id, "u_light_position", i);
    p.light_ambient[i] = element(p.id, "u_light_ambient", i), p.light_diffuse[i] = element(p.id, "u_light_diffuse", i);
    p.light_specular[i] = element(p.id, "u_light_specular", i),
    p.light_attenuation[i] = element(p.id, "u_light_attenuation", i);
    p.spot_direction[i] = element(p.id, "u_spot_direction", i),
    p.spot_exponent[i] = element(p.id, "u_spot_exponent", i);
    p.spot_cos_cutoff[i] = element(p.id, "u_spot_cos_cutoff", i);
  }
  return p;
}

void set(GLint location, const Vec4f& v) { glUniform4f(location, v.x, v.y, v.z, v.w); }

}  // namespace

GLuint link_program(const char* vertex_source, const char* fragment_source, const char* what) {
  const GLuint program = glCreateProgram();
  const GLuint vertex = compile_shader(GL_VERTEX_SHADER, vertex_source, what),
               fragment = compile_shader(GL_FRAGMENT_SHADER, fragment_source, what);
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  if (!ok) throw Error(std::string(what) + " does not link");
  return program;
}

GLuint compile_shader(GLenum type, const char* source, const char* what) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw Error(std::string(what) + " does not compile: " + log);
  }
  return shader;
}

void use_fixed_function_program(const FixedFunctionInputs& in) {
  static const Program p = build();
  glUseProgram(p.id);
  glUniformMatrix4fv(p.modelview, 1, GL_FALSE, in.modelview.data());
  glUniformMatrix4fv(p.projection, 1, GL_FALSE, in.projection.data());
  glUniform1f(p.point_size, in.point_size);
  glUniform1i(p.texture_mode, static_cast<int>(in.texture));
  glUniform1i(p.texture_has_alpha, in.texture_has_alpha);
  glUniform1i(p.texture, 0);
  glUniform1i(p.flat, in.flat);
  glUniform1i(p.clip, in.clip);
  set(p.clip_plane, in.clip_plane);
  glUniform1i(p.lighting, in.lighting);
  if (!in.lighting) return;
  const Mat3f normal = normal_matrix(in.modelview);
  glUniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, normal.data());
  glUniform1i(p.normal_mode, in.normal_mode);
  // GL_RESCALE_NORMAL: the factor that makes a unit normal unit again under a uniform scale.
  const Vec3f third_row = normal.row(2);
  const float row_length = std::sqrt(dot(third_row, third_row));
  glUniform1f(p.normal_scale, row_length > 0 ? 1.0f / row_length : 1.0f);
  glUniform1i(p.color_material, in.color_material);
  glUniform1i(p.local_viewer, in.local_viewer);
  glUniform1i(p.separate_specular, in.separate_specular);
  set(p.scene_ambient, in.scene_ambient);
  set(p.ambient, in.material.ambient), set(p.diffuse, in.material.diffuse), set(p.specular, in.material.specular);
  set(p.emission, in.material.emission);
  glUniform1f(p.shininess, in.material.shininess);
  for (int i = 0; i < kLights; ++i) {
    const Light& l = in.lights[i];
    glUniform1i(p.light_on[i], l.enabled);
    if (!l.enabled) continue;
    set(p.light_position[i], l.eye_position);
    set(p.light_ambient[i], l.ambient), set(p.light_diffuse[i], l.diffuse), set(p.light_specular[i], l.specular);
    glUniform3f(p.light_attenuation[i], l.attenuation.x, l.attenuation.y, l.attenuation.z);
    glUniform3f(p.spot_direction[i], l.eye_spot_direction.x, l.eye_spot_direction.y, l.eye_spot_direction.z);
    glUniform1f(p.spot_exponent[i], l.spot_exponent);
    glUniform1f(p.spot_cos_cutoff[i], l.spot_cutoff >= 180 ? -2.0f : std::cos(l.spot_cutoff * 3.14159265358979f / 180));
  }
}

}  // namespace cglab::gl::web
