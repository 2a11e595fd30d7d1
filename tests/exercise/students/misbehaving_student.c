/* A library that misbehaves, for the exercise tests: BEHAVIOR 1 crashes (a null pointer), 2 never
 * returns, 3 gives NaN, 4 throws nothing but exits the process. Its raster scan_convert_triangle
 * does so on every call (3: a pixel with a NaN colour); its particles euler_step on the third
 * particle of the child's life (the first two are moved by p += dt v alone, without forces), to
 * show that the lab leaves a whole batch alone; its flight follow_camera on every call; its raytrace
 * intersect_sphere on every call (3: a NaN t). */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

/* Returns only for BEHAVIOR 3, having made *value NaN. */
static void misbehave(double* value) {
  (void)value;
#if BEHAVIOR == 1
  volatile int* nowhere = NULL;
  *nowhere = (int)*value;
#elif BEHAVIOR == 2
  volatile int forever = 1;
  while (forever) {
  }
#elif BEHAVIOR == 3
  *value = NAN;
#else
  exit(3);
#endif
}

static cglab_status scan_convert_triangle(cglab_frame_buffer* f, const cglab_vertex vertices[3]) {
  double red = 0;
  misbehave(&red);
  f->set_pixel(f, vertices[0].x, vertices[0].y, red, 0, 0);
  return NULL;
}

static const cglab_raster_table table = {scan_convert_triangle};

CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}

static cglab_status euler_step(const cglab_particle_parameters* q, cglab_particle* s) {
  static int calls = 0;
  if (++calls == 3) misbehave(&s->v.x);
  s->p.x += q->dt * s->v.x, s->p.y += q->dt * s->v.y, s->p.z += q->dt * s->v.z;
  return NULL;
}

static const cglab_particles_table particles_table = {euler_step, NULL, NULL};

CGLAB_EXPORT const cglab_particles_table* cglab_particles_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &particles_table : NULL;
}

static cglab_status follow_camera(const cglab_camera* camera, const cglab_mat4* pose, cglab_mat4* C, cglab_mat4* T) {
  double distance = camera->distance;
  misbehave(&distance);
  *C = *pose, *T = *pose;
  C->m[2][3] = distance;
  return NULL;
}

static const cglab_flight_table flight_table = {follow_camera, NULL};

CGLAB_EXPORT const cglab_flight_table* cglab_flight_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &flight_table : NULL;
}

static cglab_status intersect_sphere(const cglab_ray* ray, const cglab_sphere* sphere, int* hit, double* t) {
  (void)ray, (void)sphere;
  *t = 1;
  misbehave(t);
  *hit = 1;
  return NULL;
}

static const cglab_raytrace_table raytrace_table = {intersect_sphere, NULL, NULL, NULL, NULL, NULL};

CGLAB_EXPORT const cglab_raytrace_table* cglab_raytrace_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &raytrace_table : NULL;
}
