/* The 4x4 matrix helpers the test students' rotations and flight libraries share (a student
 * would keep their own; these are written from the definitions, not from cglab). */
#ifndef STUDENT_MATRIX_H
#define STUDENT_MATRIX_H

#include <cglab/exercise.h>
#include <string.h>

static const double kPi = 3.14159265358979323846;

static void identity(cglab_mat4* m) {
  memset(m, 0, sizeof *m);
  for (int i = 0; i < 4; ++i) m->m[i][i] = 1;
}

/* out = a b (out may be a or b) */
static void multiply(const cglab_mat4* a, const cglab_mat4* b, cglab_mat4* out) {
  cglab_mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      r.m[i][j] = 0;
      for (int k = 0; k < 4; ++k) r.m[i][j] += a->m[i][k] * b->m[k][j];
    }
  *out = r;
}

#endif
