/* cglab exercises: the C interface between a student's library and cglab (docs/exercises.md).
 *
 * A student writes the course's algorithms (the spec's Assignments 1-5) as plain C functions and
 * builds them into one shared library. cglab runs that library in a child process: `cglab grade
 * LAB --student LIB.so` compares every function with cglab's own reference, and `cglab gui LAB
 * --student LIB.so` runs the lab with the student's functions.
 *
 * The library exports one function per lab it implements, returning that lab's table of
 * function pointers (NULL where the student has nothing: cglab then uses its reference):
 *
 *   CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version);
 *
 * It receives CGLAB_EXERCISE_ABI_VERSION of the cglab that loads it and returns NULL if it was
 * built for another version. Every exercise function returns a cglab_status: NULL when it did its
 * work, else a short message of its own ("not implemented", "degenerate input"), which counts as
 * a failed case in the grader and as "uses the reference" in the lab.
 *
 * Conventions (the spec's and cglab's): matrices are row-major in mathematical order (m[row][col],
 * column 3 holds a translation, points are columns: p' = M p); angles are degrees; colours of the
 * frame buffer are levels 0-255, those of the ray tracer 0-1; frame-buffer y counts from the
 * bottom. This header holds types only: no algorithm of cglab's is in it. */
#ifndef CGLAB_EXERCISE_H
#define CGLAB_EXERCISE_H

#define CGLAB_EXERCISE_ABI_VERSION 1

#if defined(__GNUC__) || defined(__clang__)
#define CGLAB_EXPORT __attribute__((visibility("default")))
#else
#define CGLAB_EXPORT
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef const char* cglab_status; /* NULL: done; otherwise why not ("not implemented") */

typedef struct {
  double x, y, z;
} cglab_vec3;

typedef struct {
  double m[4][4]; /* m[row][column] */
} cglab_mat4;

enum { CGLAB_AXIS_X = 0, CGLAB_AXIS_Y = 1, CGLAB_AXIS_Z = 2 };

/* ---- raster: Assignment 1, scan conversion ------------------------------------------------- */

typedef struct {
  int x, y;       /* frame-buffer pixel, y from the bottom */
  double r, g, b; /* colour levels 0-255 */
} cglab_vertex;

/* The simulated frame buffer: width x height pixels, (0, 0) at the bottom left. set_pixel stores
 * one pixel's colour (levels 0-255, rounded by cglab); pixels outside the buffer are ignored. */
typedef struct cglab_frame_buffer {
  int width, height;
  void (*set_pixel)(struct cglab_frame_buffer* frame, int x, int y, double r, double g, double b);
  void* host; /* cglab's; leave it alone */
} cglab_frame_buffer;

typedef struct {
  cglab_status (*scan_convert_triangle)(cglab_frame_buffer* frame, const cglab_vertex vertices[3]);
} cglab_raster_table;

/* ---- rotations: Assignment 2, four representations of one orientation ---------------------- */
/* axis: CGLAB_AXIS_X/Y/Z; sign: +1 or -1 (a 15 degree turn, counter-clockwise looking down the
 * axis toward the origin, as glRotatef). Quaternions are q[4] = {w, x, y, z}. */

typedef struct {
  cglab_status (*euler_apply)(double angles_deg[3], int axis, int sign);
  cglab_status (*euler_matrix)(const double angles_deg[3], cglab_mat4* modeling);
  cglab_status (*local_matrix_apply)(cglab_mat4* orientation, int axis, int sign);
  cglab_status (*world_matrix_apply)(cglab_mat4* orientation, int axis, int sign);
  cglab_status (*matrix_to_gl)(const cglab_mat4* orientation, float gl_matrix[16]);
  cglab_status (*quaternion_apply)(double q[4], int axis, int sign);
  cglab_status (*quaternion_to_rotate)(const double q[4], double* angle_deg, double axis[3]);
} cglab_rotations_table;

/* ---- flight: Assignment 3, the follow camera and the ground shadow ------------------------- */

typedef struct {
  double azimuth_deg, elevation_deg, distance;
  int chase; /* 0: the camera's frame T follows the helicopter's position only; 1: its whole pose */
} cglab_camera;

typedef struct {
  cglab_status (*follow_camera)(const cglab_camera* camera, const cglab_mat4* pose, cglab_mat4* C, cglab_mat4* T);
  cglab_status (*shadow_matrix)(const cglab_vec3* light, double ground_y, cglab_mat4* shadow);
} cglab_flight_table;

/* ---- raytrace: Assignment 4, ray casting ------------------------------------------------------ */

typedef struct {
  cglab_vec3 origin, direction; /* p(t) = origin + t direction; direction not necessarily unit */
} cglab_ray;

typedef struct {
  cglab_vec3 center;
  double radius;
} cglab_sphere;

typedef struct {
  cglab_vec3 normal; /* unit */
  double offset;     /* the points p with normal . p = offset */
} cglab_plane;

typedef struct {
  cglab_vec3 v0, v1, v2;
} cglab_triangle;

typedef struct {
  cglab_vec3 position, intensity;
} cglab_light;

typedef struct {
  cglab_vec3 ka, kd, ks;
  double shininess;
} cglab_material;

/* One surface point to shade, and the scene's objects that may cast shadows on it. */
typedef struct {
  cglab_vec3 point;
  cglab_vec3 normal; /* unit, facing the viewer */
  cglab_vec3 view;   /* unit, from the point toward the viewer (V = -d/|d|) */
  cglab_material material;
  cglab_vec3 ambient; /* Ia */
  const cglab_light* lights;
  int light_count;
  const cglab_sphere* spheres;
  int sphere_count;
  const cglab_plane* planes;
  int plane_count;
  const cglab_triangle* triangles;
  int triangle_count;
} cglab_shading;

typedef struct {
  /* The closest t > 0 where the ray meets the object: *hit = 1 and *t, or *hit = 0. */
  cglab_status (*intersect_sphere)(const cglab_ray* ray, const cglab_sphere* sphere, int* hit, double* t);
  cglab_status (*intersect_plane)(const cglab_ray* ray, const cglab_plane* plane, int* hit, double* t);
  cglab_status (*intersect_triangle)(const cglab_ray* ray, const cglab_triangle* triangle, int* hit, double* t);
  /* The illumination equation with shadows, without the reflected and refracted terms. */
  cglab_status (*illuminate)(const cglab_shading* shading, cglab_vec3* color);
  /* d: unit incoming direction, n: unit normal facing against d. */
  cglab_status (*reflect)(const cglab_vec3* d, const cglab_vec3* n, cglab_vec3* reflected);
  /* eta = n1 / n2; *total_internal = 1 (and *refracted untouched) when there is no refracted ray. */
  cglab_status (*refract)(const cglab_vec3* d, const cglab_vec3* n, double eta, int* total_internal,
                          cglab_vec3* refracted);
} cglab_raytrace_table;

/* ---- particles: Assignment 5, particles and the Bezier curve --------------------------------- */

typedef struct {
  cglab_vec3 p, v;
  double mass;
} cglab_particle;

typedef struct {
  cglab_vec3 center;
  double radius;
} cglab_obstacle;

typedef struct {
  double dt, k1, k2, restitution;
  cglab_vec3 wind, attractor;
  const cglab_obstacle* obstacles;
  int obstacle_count;
} cglab_particle_parameters;

typedef struct {
  /* Forces from the old state, then explicit Euler: p += dt v, v += dt a. */
  cglab_status (*euler_step)(const cglab_particle_parameters* parameters, cglab_particle* particle);
  /* The obstacles in order, each on the result of the previous one. */
  cglab_status (*bounce)(const cglab_particle_parameters* parameters, cglab_particle* particle);
  /* One cubic Bezier segment: geometry holds P1..P4 (4 rows of `dimension` values); samples
   * receives steps + 1 rows, t = j / steps, by forward differences. */
  cglab_status (*bezier_samples)(const double* geometry, int dimension, int steps, double* samples);
} cglab_particles_table;

/* What a student library exports (any subset). */
CGLAB_EXPORT const cglab_raster_table* cglab_raster_exercises(int abi_version);
CGLAB_EXPORT const cglab_rotations_table* cglab_rotations_exercises(int abi_version);
CGLAB_EXPORT const cglab_flight_table* cglab_flight_exercises(int abi_version);
CGLAB_EXPORT const cglab_raytrace_table* cglab_raytrace_exercises(int abi_version);
CGLAB_EXPORT const cglab_particles_table* cglab_particles_exercises(int abi_version);

#ifdef __cplusplus
}
#endif

#endif /* CGLAB_EXERCISE_H */
