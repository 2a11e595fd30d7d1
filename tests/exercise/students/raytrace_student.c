/* A student's Assignment 4 pieces, written from the spec for the exercise tests. BUG: 0 none;
 * 1 the sphere's nearer root only (a ray from inside misses); 2 the specular term without the
 * shadow test; 3 refraction with n2/n1 for n1/n2. */
#include <cglab/exercise.h>
#include <math.h>
#include <stddef.h>

#ifndef BUG
#define BUG 0
#endif

static double dot3(cglab_vec3 a, cglab_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static cglab_vec3 sub3(cglab_vec3 a, cglab_vec3 b) { return (cglab_vec3){a.x - b.x, a.y - b.y, a.z - b.z}; }
static cglab_vec3 add3(cglab_vec3 a, cglab_vec3 b) { return (cglab_vec3){a.x + b.x, a.y + b.y, a.z + b.z}; }
static cglab_vec3 scale3(cglab_vec3 a, double s) { return (cglab_vec3){a.x * s, a.y * s, a.z * s}; }
static cglab_vec3 mul3(cglab_vec3 a, cglab_vec3 b) { return (cglab_vec3){a.x * b.x, a.y * b.y, a.z * b.z}; }
static cglab_vec3 cross3(cglab_vec3 a, cglab_vec3 b) {
  return (cglab_vec3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static cglab_vec3 unit3(cglab_vec3 a) { return scale3(a, 1 / sqrt(dot3(a, a))); }

static cglab_status intersect_sphere(const cglab_ray* ray, const cglab_sphere* s, int* hit, double* t) {
  const cglab_vec3 f = sub3(ray->origin, s->center);
  const double a = dot3(ray->direction, ray->direction), b = 2 * dot3(f, ray->direction);
  const double c = dot3(f, f) - s->radius * s->radius, disc = b * b - 4 * a * c;
  *hit = 0;
  if (disc < 0) return NULL;
  const double t0 = (-b - sqrt(disc)) / (2 * a), t1 = (-b + sqrt(disc)) / (2 * a);
  if (t0 > 0) {
    *hit = 1, *t = t0;
#if BUG != 1
  } else if (t1 > 0) {
    *hit = 1, *t = t1;
#endif
  }
  (void)t1;
  return NULL;
}

static cglab_status intersect_plane(const cglab_ray* ray, const cglab_plane* p, int* hit, double* t) {
  const double denom = dot3(p->normal, ray->direction);
  *hit = 0;
  if (denom == 0) return NULL;
  const double at = (p->offset - dot3(p->normal, ray->origin)) / denom;
  if (at > 0) *hit = 1, *t = at;
  return NULL;
}

static cglab_status intersect_triangle(const cglab_ray* ray, const cglab_triangle* tri, int* hit, double* t) {
  const cglab_vec3 e1 = sub3(tri->v1, tri->v0), e2 = sub3(tri->v2, tri->v0);
  const cglab_vec3 p = cross3(ray->direction, e2);
  const double det = dot3(e1, p);
  *hit = 0;
  if (fabs(det) < 1e-15) return NULL;
  const cglab_vec3 s = sub3(ray->origin, tri->v0);
  const double u = dot3(s, p) / det;
  if (u < 0 || u > 1) return NULL;
  const cglab_vec3 q = cross3(s, e1);
  const double v = dot3(ray->direction, q) / det;
  if (v < 0 || u + v > 1) return NULL;
  const double at = dot3(e2, q) / det;
  if (at > 0) *hit = 1, *t = at;
  return NULL;
}

/* Whether anything lies on the segment from `from` to the light (t in (0, 1)). */
static int blocked(const cglab_shading* s, cglab_vec3 from, cglab_vec3 to) {
  const cglab_ray ray = {from, sub3(to, from)};
  int hit = 0;
  double t = 0;
  for (int i = 0; i < s->sphere_count; ++i)
    if (intersect_sphere(&ray, &s->spheres[i], &hit, &t), hit && t < 1) return 1;
  for (int i = 0; i < s->plane_count; ++i)
    if (intersect_plane(&ray, &s->planes[i], &hit, &t), hit && t < 1) return 1;
  for (int i = 0; i < s->triangle_count; ++i)
    if (intersect_triangle(&ray, &s->triangles[i], &hit, &t), hit && t < 1) return 1;
  return 0;
}

static cglab_status illuminate(const cglab_shading* s, cglab_vec3* color) {
  const cglab_material* m = &s->material;
  *color = mul3(m->ka, s->ambient);
  const cglab_vec3 origin = add3(s->point, scale3(s->normal, 1e-6));
  for (int i = 0; i < s->light_count; ++i) {
    const cglab_light* light = &s->lights[i];
    const cglab_vec3 l = unit3(sub3(light->position, s->point));
    const double nl = dot3(s->normal, l);
    if (nl <= 0) continue;
    const int hidden = blocked(s, origin, light->position);
    const cglab_vec3 r = sub3(scale3(s->normal, 2 * nl), l);
    const double rv = fmax(0, dot3(r, s->view));
    const cglab_vec3 specular = scale3(m->ks, pow(rv, m->shininess));
    if (!hidden) *color = add3(*color, mul3(light->intensity, add3(scale3(m->kd, nl), specular)));
#if BUG == 2
    else
      *color = add3(*color, mul3(light->intensity, specular));
#endif
  }
  return NULL;
}

static cglab_status reflect(const cglab_vec3* d, const cglab_vec3* n, cglab_vec3* out) {
  *out = sub3(*d, scale3(*n, 2 * dot3(*d, *n)));
  return NULL;
}

static cglab_status refract(const cglab_vec3* d, const cglab_vec3* n, double eta, int* total_internal,
                            cglab_vec3* out) {
#if BUG == 3
  eta = 1 / eta;
#endif
  const double cos_i = -dot3(*d, *n), k = 1 - eta * eta * (1 - cos_i * cos_i);
  *total_internal = k < 0;
  if (k >= 0) *out = add3(scale3(*d, eta), scale3(*n, eta * cos_i - sqrt(k)));
  return NULL;
}

static const cglab_raytrace_table table = {intersect_sphere, intersect_plane, intersect_triangle,
                                           illuminate,       reflect,         refract};

CGLAB_EXPORT const cglab_raytrace_table* cglab_raytrace_exercises(int abi_version) {
  return abi_version == CGLAB_EXERCISE_ABI_VERSION ? &table : NULL;
}
