// See gl_call.h.
#include "rotations/gl_call.h"

#include <cstdio>

namespace cglab::rotations {

GlCall GlCall::translate(const Vec3d& offset) {
  GlCall c;
  c.op = Op::Translate;
  c.vector = offset;
  return c;
}

GlCall GlCall::rotate(double degrees, const Vec3d& axis) {
  GlCall c;
  c.op = Op::Rotate;
  c.degrees = degrees;
  c.vector = axis;
  return c;
}

GlCall GlCall::mult_matrix(const Mat4d& m) {
  GlCall c;
  c.op = Op::MultMatrix;
  c.matrix = m;
  return c;
}

std::string GlCall::text() const {
  char buffer[160];
  switch (op) {
    case Op::Translate:
      std::snprintf(buffer, sizeof buffer, "glTranslatef(%.6g, %.6g, %.6g)", vector.x, vector.y, vector.z);
      break;
    case Op::Rotate:
      std::snprintf(buffer, sizeof buffer, "glRotatef(%.6g, %.6g, %.6g, %.6g)", degrees, vector.x, vector.y, vector.z);
      break;
    case Op::MultMatrix:
      std::snprintf(buffer, sizeof buffer, "glMultMatrixf(M)");
      break;
  }
  return buffer;
}

Mat4d GlCall::effect() const {
  switch (op) {
    case Op::Translate:
      return translation(vector);
    case Op::Rotate:
      return rotation_axis_angle(vector, cglab::radians(degrees));
    case Op::MultMatrix:
      return matrix;
  }
  return Mat4d::identity();
}

Mat4d compose(const std::vector<GlCall>& calls) {
  Mat4d m = Mat4d::identity();
  for (const auto& call : calls) m = m * call.effect();
  return m;
}

}  // namespace cglab::rotations
