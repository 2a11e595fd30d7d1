/* A student's Assignment 2, written from the spec for the exercise tests. BUG: 0 none; 1 the
 * local-matrix helicopter turns about the world's axes (R M for M R); 2 the Euler matrix in the
 * wrong order (Rz Ry Rx); 3 glMultMatrixf given the matrix row by row. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "student_matrix.h"

#ifndef BUG
#define BUG 0
#endif

static void rotation(int axis, double degrees, cglab_mat4* m) {
  const double a = degrees * kPi / 180, c = cos(a), s = sin(a);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3; /* the plane the turn moves */
  identity(m);
  m->m[i][i] = c;
  m->m[i][j] = -s;
  m->m[j][i] = s;
  m->m[j][j] = c;
}

static cglab_status euler_apply(double angles[3], int axis, int sign) {
  angles[axis] += sign * 15.0;
  return NULL;
}

static cglab_status euler_matrix(const double angles[3], cglab_mat4* out) {
  cglab_mat4 x, y, z;
  rotation(0, angles[0], &x);
  rotation(1, angles[1], &y);
  rotation(2, angles[2], &z);
#if BUG == 2
  multiply(&z, &y, out);
  multiply(out, &x, out);
#else
  multiply(&x, &y, out);
  multiply(out, &z, out);
#endif
  return NULL;
}

static cglab_status local_matrix_apply(cglab_mat4* m, int axis, int sign) {
  cglab_mat4 r;
  rotation(axis, sign * 15.0, &r);
#if BUG == 1
  multiply(&r, m, m);
#else
  multiply(m, &r, m);
#endif
  return NULL;
}

static cglab_status world_matrix_apply(cglab_mat4* m, int axis, int sign) {
  cglab_mat4 r;
  rotation(axis, sign * 15.0, &r);
  multiply(&r, m, m);
  return NULL;
}

static cglab_status matrix_to_gl(const cglab_mat4* m, float gl[16]) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
#if BUG == 3
      gl[r * 4 + c] = (float)m->m[r][c];
#else
      gl[c * 4 + r] = (float)m->m[r][c];
#endif
  return NULL;
}

static cglab_status quaternion_apply(double q[4], int axis, int sign) {
  const double half = sign * 7.5 * kPi / 180;
  double u[4] = {cos(half), 0, 0, 0};
  u[1 + axis] = sin(half);
  const double w = q[0] * u[0] - q[1] * u[1] - q[2] * u[2] - q[3] * u[3];
  const double x = q[0] * u[1] + q[1] * u[0] + q[2] * u[3] - q[3] * u[2];
  const double y = q[0] * u[2] - q[1] * u[3] + q[2] * u[0] + q[3] * u[1];
  const double z = q[0] * u[3] + q[1] * u[2] - q[2] * u[1] + q[3] * u[0];
  q[0] = w, q[1] = x, q[2] = y, q[3] = z;
  return NULL;
}

static cglab_status quaternion_to_rotate(const double q[4], double* angle, double axis[3]) {
  const double w = q[0] > 1 ? 1 : q[0] < -1 ? -1 : q[0];
  const double s = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  *angle = 2 * acos(w) * 180 / kPi;
  if (s < 1e-12) {
    axis[0] = 1, axis[1] = 0, axis[2] = 0;
  } else {
    axis[0] = q[1] / s, axis[1] = q[2] / s, axis[2] = q[3] / s;
  }
  return NULL;
}

static const cglab_rotations_table table = {euler_apply,  euler_matrix,     local_matrix_apply,  world_matrix_apply,
                                            matrix_to_gl, quaternion_apply, quaternion_to_rotate};

CGLAB_EXPORT const cglab_rotations_table* cglab_rotations_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}
