// One legacy-GL modeling call (glTranslatef, glRotatef, glMultMatrixf) recorded as data. Each
// orientation scheme says which calls build its modeling transform; the lab replays exactly this
// list under the view transform, and the panel prints it, so "which GL calls built this
// helicopter's transform" is answered by the same data that drew it (Assignment 2).
#pragma once

#include <string>
#include <vector>

#include "core/math/mat.h"

namespace cglab::rotations {

struct GlCall {
  enum class Op { Translate, Rotate, MultMatrix };
  Op op = Op::Translate;
  Vec3d vector{};      // Translate: the offset; Rotate: the axis
  double degrees = 0;  // Rotate only: the angle, as glRotatef takes it
  Mat4d matrix{};      // MultMatrix only: the matrix in mathematical order

  static GlCall translate(const Vec3d& offset);
  static GlCall rotate(double degrees, const Vec3d& axis);
  static GlCall mult_matrix(const Mat4d& m);

  // "glTranslatef(6, 0, 0)", "glRotatef(15, 1, 0, 0)", "glMultMatrixf(M)" (M printed apart).
  std::string text() const;
  // The matrix this call multiplies onto the right of the current matrix (the GL definition).
  Mat4d effect() const;
};

// The product the calls build when issued in order: effect(c0) · effect(c1) · … ("left to right").
Mat4d compose(const std::vector<GlCall>& calls);

}  // namespace cglab::rotations
