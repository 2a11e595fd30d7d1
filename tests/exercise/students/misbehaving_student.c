/* A raster library that misbehaves, for the exercise tests: BEHAVIOR 1 crashes (a null pointer),
 * 2 never returns, 3 sets pixels with NaN colours, 4 throws nothing but exits the process. */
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
