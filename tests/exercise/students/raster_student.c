/* A student's Assignment 1, written from the spec for the exercise tests (not from cglab's
 * code). BUG selects a mistake: 0 none; 1 floor(xL) for ceil(xL); 2 the span's colour starts at
 * R_L, without the (ceil(xL) - xL) dR step; 3 the top scan line y2 is left out. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>

#ifndef BUG
#define BUG 0
#endif

#define ON_PIXEL 1e-6 /* an intersection a hair beside a pixel centre, from the DDA's rounding */

typedef struct {
  double x, dx, c[3], dc[3];
} edge;

static edge start(const cglab_vertex* a, const cglab_vertex* b) {
  edge e;
  const double dy = b->y - a->y;
  const double ca[3] = {a->r, a->g, a->b}, cb[3] = {b->r, b->g, b->b};
  e.x = a->x;
  e.dx = dy != 0 ? (b->x - a->x) / dy : 0;
  for (int k = 0; k < 3; ++k) {
    e.c[k] = ca[k];
    e.dc[k] = dy != 0 ? (cb[k] - ca[k]) / dy : 0;
  }
  return e;
}

static void span(cglab_frame_buffer* f, int y, const edge* l, const edge* r) {
  if (y < 0 || y >= f->height) return;
  const double width = r->x - l->x;
  double d[3], c[3];
#if BUG == 1
  const int first = (int)floor(l->x + ON_PIXEL);
#else
  const int first = (int)ceil(l->x - ON_PIXEL);
#endif
  const int last = (int)floor(r->x + ON_PIXEL);
  for (int k = 0; k < 3; ++k) {
    d[k] = width < ON_PIXEL ? 0 : (r->c[k] - l->c[k]) / width;
#if BUG == 2
    c[k] = l->c[k];
#else
    c[k] = l->c[k] + (first - l->x) * d[k];
#endif
  }
  for (int x = first; x <= last; ++x) {
    if (x >= 0 && x < f->width) f->set_pixel(f, x, y, c[0], c[1], c[2]);
    for (int k = 0; k < 3; ++k) c[k] += d[k];
  }
}

static void walk(cglab_frame_buffer* f, int from, int to, edge* l, edge* r) {
  for (int y = from; y <= to; ++y) {
    span(f, y, l, r);
    l->x += l->dx;
    r->x += r->dx;
    for (int k = 0; k < 3; ++k) l->c[k] += l->dc[k], r->c[k] += r->dc[k];
  }
}

static cglab_status scan_convert_triangle(cglab_frame_buffer* f, const cglab_vertex vertices[3]) {
  cglab_vertex v[3] = {vertices[0], vertices[1], vertices[2]};
  for (int i = 1; i < 3; ++i) /* insertion sort by y, ties in order */
    for (int j = i; j > 0 && v[j].y < v[j - 1].y; --j) {
      const cglab_vertex t = v[j];
      v[j] = v[j - 1];
      v[j - 1] = t;
    }
  if (v[0].y == v[2].y) { /* one line: from the least x to the greatest, through the middle one */
    for (int i = 1; i < 3; ++i)
      for (int j = i; j > 0 && v[j].x < v[j - 1].x; --j) {
        const cglab_vertex t = v[j];
        v[j] = v[j - 1];
        v[j - 1] = t;
      }
    for (int k = 0; k < 2; ++k) {
      edge l = start(&v[k], &v[k]), r = start(&v[k + 1], &v[k + 1]);
      span(f, v[0].y, &l, &r);
    }
    return NULL;
  }
  const long long side =
      (long long)(v[2].x - v[0].x) * (v[1].y - v[0].y) - (long long)(v[2].y - v[0].y) * (v[1].x - v[0].x);
  const int long_left = side < 0;
  edge e02 = start(&v[0], &v[2]), e01 = start(&v[0], &v[1]);
  walk(f, v[0].y, v[1].y - 1, long_left ? &e02 : &e01, long_left ? &e01 : &e02);
  edge e12 = start(&v[1], &v[2]);
#if BUG == 3
  walk(f, v[1].y, v[2].y - 1, long_left ? &e02 : &e12, long_left ? &e12 : &e02);
#else
  walk(f, v[1].y, v[2].y, long_left ? &e02 : &e12, long_left ? &e12 : &e02);
#endif
  return NULL;
}

static const cglab_raster_table table = {scan_convert_triangle};

CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}
