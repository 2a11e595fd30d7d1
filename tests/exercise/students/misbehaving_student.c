/* A raster library that misbehaves, for the exercise tests: BEHAVIOR 1 crashes (a null pointer),
 * 2 never returns, 3 sets pixels with NaN colours, 4 throws nothing but exits the process. Its
 * particles table's euler_step does the same on the third particle of a call (the first two are
 * stepped correctly but for the forces), to show that the lab leaves a whole batch alone. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

static cglab_status scan_convert_triangle(cglab_frame_buffer* f, const cglab_vertex vertices[3]) {
#if BEHAVIOR == 1
  volatile int* nowhere = NULL;
  *nowhere = vertices[0].x;
#elif BEHAVIOR == 2
  volatile int forever = 1;
  while (forever) {
  }
#elif BEHAVIOR == 3
  f->set_pixel(f, vertices[0].x, vertices[0].y, NAN, 0, 0);
#else
  exit(3);
#endif
  (void)f;
  (void)vertices;
  return NULL;
}

static const cglab_raster_table table = {scan_convert_triangle};

CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}

static cglab_status euler_step(const cglab_particle_parameters* q, cglab_particle* s) {
  static int calls = 0;
  if (++calls == 3) {
#if BEHAVIOR == 1
    volatile int* nowhere = NULL;
    *nowhere = 1;
#elif BEHAVIOR == 2
    volatile int forever = 1;
    while (forever) {
    }
#elif BEHAVIOR == 3
    s->v.x = NAN;
#else
    exit(3);
#endif
  }
  s->p.x += q->dt * s->v.x, s->p.y += q->dt * s->v.y, s->p.z += q->dt * s->v.z;
  return NULL;
}

static const cglab_particles_table particles_table = {euler_step, NULL, NULL};

CGLAB_EXPORT const cglab_particles_table* cglab_particles_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &particles_table : NULL;
}
