// See draw.h.
#include "gl/draw.h"

#include <cmath>

#include "geometry/surfaces.h"

namespace cglab::gl {

namespace {

// One arrow along `axis` (unit, principal) with its cone head.
void draw_arrow(const Vec3d& axis, double length, const Vec3f& color) {
  glColor3f(color.x, color.y, color.z);
  glBegin(GL_LINES);
  glVertex3d(0, 0, 0);
  glVertex3d(axis.x * length, axis.y * length, axis.z * length);
  glEnd();
  // Two unit vectors perpendicular to the axis span the cone's base circle.
  const Vec3d u = std::abs(axis.x) > 0.5 ? Vec3d{0, 1, 0} : Vec3d{1, 0, 0};
  const Vec3d v = cross(axis, u);
  const double head = 0.12 * length, radius = 0.04 * length;
  const Vec3d tip = axis * length, base = axis * (length - head);
  constexpr int kSegments = 12;
  glBegin(GL_TRIANGLE_FAN);
  glVertex3d(tip.x, tip.y, tip.z);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2 * pi * i / kSegments;
    const Vec3d p = base + (u * std::cos(a) + v * std::sin(a)) * radius;
    glVertex3d(p.x, p.y, p.z);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);  // the cone's base disk, so the head looks solid from behind
  glVertex3d(base.x, base.y, base.z);
  for (int i = kSegments; i >= 0; --i) {
    const double a = 2 * pi * i / kSegments;
    const Vec3d p = base + (u * std::cos(a) + v * std::sin(a)) * radius;
    glVertex3d(p.x, p.y, p.z);
  }
  glEnd();
}

}  // namespace

void draw_axes(double length, float line_width) {
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_LINE_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glLineWidth(line_width);
  draw_arrow({1, 0, 0}, length, {0.95f, 0.1f, 0.1f});
  draw_arrow({0, 1, 0}, length, {0.1f, 0.85f, 0.1f});
  draw_arrow({0, 0, 1}, length, {0.15f, 0.3f, 1.0f});
  glPopAttrib();
}

void draw_immediate(const geometry::Mesh& mesh, bool with_colors) {
  glBegin(GL_TRIANGLES);
  for (const auto i : mesh.indices) {
    const auto& v = mesh.vertices[i];
    if (with_colors) glColor3f(v.color.x, v.color.y, v.color.z);
    glNormal3f(v.normal.x, v.normal.y, v.normal.z);
    glTexCoord2f(v.uv.x, v.uv.y);
    glVertex3f(v.position.x, v.position.y, v.position.z);
  }
  glEnd();
}

void draw_sphere(double radius) {
  static const geometry::Mesh unit = geometry::sphere(1.0, 20, 12);
  glPushMatrix();
  glScaled(radius, radius, radius);  // uniform scale of a unit sphere: normals stay unit under lighting
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_RESCALE_NORMAL);  // … once GL rescales them back (cheaper than GL_NORMALIZE)
  draw_immediate(unit, false);
  glPopAttrib();
  glPopMatrix();
}

PixelProjection::PixelProjection(int width, int height) {
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
}

PixelProjection::~PixelProjection() {
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
}

GLuint upload_texture(const Image& image) {
  const GLenum formats[] = {0, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA};
  const GLenum format = image.channels >= 1 && image.channels <= 4 ? formats[image.channels] : GL_RGB;
  // GL's row 0 is the bottom; flipping makes texture coordinate v = 0 the image's bottom row.
  const Image bottom_up = image.flipped_vertically();
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), image.width, image.height, 0, format, GL_UNSIGNED_BYTE,
               bottom_up.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  // Bilinear within the nearest mip level: no shimmer on the ground at grazing angles, and on a
  // software rasteriser (llvmpipe) far cheaper than trilinear.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

void release_texture(GLuint& texture) {
  if (texture) glDeleteTextures(1, &texture);
  texture = 0;
}

}  // namespace cglab::gl
