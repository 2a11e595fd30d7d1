/* A student's Assignment 5 pieces, written from the spec for the exercise tests. BUG: 0 none;
 * 1 the drag without the wind (-(k2/m) v); 2 a bounce without the v . n < 0 test; 3 forward
 * differences that leave the c delta term out of the first difference. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>

#ifndef BUG
#define BUG 0
#endif

static cglab_status euler_step(const cglab_particle_parameters* q, cglab_particle* s) {
  const double d[3] = {q->attractor.x - s->p.x, q->attractor.y - s->p.y, q->attractor.z - s->p.z};
  const double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double pull = r > 0 ? q->k1 / (r * r * r) : 0; /* k1 (d/r) / r^2 */
#if BUG == 1
  const double wind[3] = {0, 0, 0};
#else
  const double wind[3] = {q->wind.x, q->wind.y, q->wind.z};
#endif
  double v[3] = {s->v.x, s->v.y, s->v.z}, a[3];
  for (int k = 0; k < 3; ++k) a[k] = pull * d[k] - q->k2 / s->mass * (v[k] - wind[k]);
  s->p.x += q->dt * v[0], s->p.y += q->dt * v[1], s->p.z += q->dt * v[2];
  s->v.x += q->dt * a[0], s->v.y += q->dt * a[1], s->v.z += q->dt * a[2];
  return NULL;
}

static cglab_status bounce(const cglab_particle_parameters* q, cglab_particle* s) {
  for (int i = 0; i < q->obstacle_count; ++i) {
    const cglab_obstacle* o = &q->obstacles[i];
    const double w[3] = {s->p.x - o->center.x, s->p.y - o->center.y, s->p.z - o->center.z};
    const double distance = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(distance < o->radius) || distance == 0) continue;
    const double n[3] = {w[0] / distance, w[1] / distance, w[2] / distance};
    const double vn = s->v.x * n[0] + s->v.y * n[1] + s->v.z * n[2];
#if BUG != 2
    if (!(vn < 0)) continue;
#endif
    /* v_t - c v_n = v - (1 + c) (v . n) n */
    s->v.x -= (1 + q->restitution) * vn * n[0];
    s->v.y -= (1 + q->restitution) * vn * n[1];
    s->v.z -= (1 + q->restitution) * vn * n[2];
  }
  return NULL;
}

static cglab_status bezier_samples(const double* g, int dimension, int steps, double* out) {
  const double basis[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
  const double h = 1.0 / steps;
  for (int k = 0; k < dimension; ++k) {
    double c[4];
    for (int r = 0; r < 4; ++r) {
      c[r] = 0;
      for (int j = 0; j < 4; ++j) c[r] += basis[r][j] * g[j * dimension + k];
    }
    double f = c[3];
#if BUG == 3
    double d1 = c[0] * h * h * h + c[1] * h * h;
#else
    double d1 = c[0] * h * h * h + c[1] * h * h + c[2] * h;
#endif
    double d2 = 6 * c[0] * h * h * h + 2 * c[1] * h * h;
    const double d3 = 6 * c[0] * h * h * h;
    for (int j = 0; j <= steps; ++j) {
      out[j * dimension + k] = f;
      f += d1, d1 += d2, d2 += d3;
    }
  }
  return NULL;
}

static const cglab_particles_table table = {euler_step, bounce, bezier_samples};

CGLAB_EXPORT const cglab_particles_table* cglab_particles_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}
