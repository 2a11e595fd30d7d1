/* A student's Assignment 3 camera and shadow, written from the spec for the exercise tests.
 * BUG: 0 none; 1 Re turns by +elevation; 2 T is always the whole pose (it turns with the
 * helicopter); 3 the shadow falls on y = 0 whatever the ground's height. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "student_matrix.h"

#ifndef BUG
#define BUG 0
#endif

static cglab_status follow_camera(const cglab_camera* camera, const cglab_mat4* pose, cglab_mat4* C, cglab_mat4* T) {
  cglab_mat4 rd, re, td;
  const double az = camera->azimuth_deg * kPi / 180;
#if BUG == 1
  const double el = camera->elevation_deg * kPi / 180;
#else
  const double el = -camera->elevation_deg * kPi / 180;
#endif
  identity(&rd);
  rd.m[0][0] = cos(az), rd.m[0][2] = sin(az), rd.m[2][0] = -sin(az), rd.m[2][2] = cos(az);
  identity(&re);
  re.m[1][1] = cos(el), re.m[1][2] = -sin(el), re.m[2][1] = sin(el), re.m[2][2] = cos(el);
  identity(&td);
  td.m[2][3] = camera->distance;
  multiply(&rd, &re, C);
  multiply(C, &td, C);
#if BUG == 2
  *T = *pose;
#else
  if (camera->chase) {
    *T = *pose;
  } else {
    identity(T);
    for (int i = 0; i < 3; ++i) T->m[i][3] = pose->m[i][3];
  }
#endif
  return NULL;
}

static cglab_status shadow_matrix(const cglab_vec3* light, double ground_y, cglab_mat4* s) {
#if BUG == 3
  const double g = 0 * ground_y;
#else
  const double g = ground_y;
#endif
  /* The shadow of P is L + t (P - L) with y = g; times (Py - Ly) that is linear in P. */
  memset(s, 0, sizeof *s);
  s->m[0][0] = g - light->y, s->m[0][1] = light->x, s->m[0][3] = -g * light->x;
  s->m[1][1] = g, s->m[1][3] = -g * light->y;
  s->m[2][1] = light->z, s->m[2][2] = g - light->y, s->m[2][3] = -g * light->z;
  s->m[3][1] = 1, s->m[3][3] = -light->y;
  return NULL;
}

static const cglab_flight_table table = {follow_camera, shadow_matrix};

CGLAB_EXPORT const cglab_flight_table* cglab_flight_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}
