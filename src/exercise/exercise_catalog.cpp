// The exercise functions per lab, their C parameters and their tasks in the spec's words
// (exercise_catalog.h). The order is the order of the fields in include/cglab/exercise.h.
#include "exercise/exercise_catalog.h"

#include <array>

#include "core/error.h"

namespace cglab::exercise {

namespace {

const std::vector<ExerciseFunction> kRaster = {
    {"scan_convert_triangle", "cglab_frame_buffer* frame, const cglab_vertex vertices[3]",
     "Assignment 1. Scan-convert one smoothly shaded triangle into the frame buffer with\n"
     "frame->set_pixel(frame, x, y, r, g, b). Sort the three vertices by y (y0 <= y1 <= y2). For each\n"
     "scan line from y0 to y1-1 compute where L01 and L02 cross it, for each scan line from y1 to y2\n"
     "where L12 and L02 cross it, and colour the pixels from ceil(xL) to floor(xR) (xL <= xR).\n"
     "Track each crossing incrementally (DDA): add the precomputed ratio (x1-x0)/(y1-y0) per line.\n"
     "Colours too: R_L and R_R start at the edge's first vertex and grow by (R1-R0)/(y1-y0) per\n"
     "line; along a span R starts at R_L + (ceil(xL) - xL) * dR and grows by dR = (R_R - R_L)/(xR - xL)\n"
     "per pixel (the same for green and blue). Colours are levels 0-255; skip pixels outside the\n"
     "frame buffer (0 <= x < width, 0 <= y < height)."},
};

const std::vector<ExerciseFunction> kRotations = {
    {"euler_apply", "double angles_deg[3], int axis, int sign",
     "Assignment 2, helicopter 1: the orientation is three X-Y-Z Euler angles (degrees). Add\n"
     "sign * 15 degrees to the angle of `axis` (CGLAB_AXIS_X, _Y or _Z)."},
    {"euler_matrix", "const double angles_deg[3], cglab_mat4* modeling",
     "Assignment 2, helicopter 1: the matrix GL builds from the Euler angles with\n"
     "glRotatef(x, 1,0,0); glRotatef(y, 0,1,0); glRotatef(z, 0,0,1) (turn about X, then the new Y,\n"
     "then the newest Z). Write it into *modeling (row-major, mathematical order)."},
    {"local_matrix_apply", "cglab_mat4* orientation, int axis, int sign",
     "Assignment 2, helicopter 2: the orientation is a 4x4 matrix M; turn it by sign * 15 degrees\n"
     "about its own (local) axis `axis`."},
    {"world_matrix_apply", "cglab_mat4* orientation, int axis, int sign",
     "Assignment 2, helicopter 3: the orientation is a 4x4 matrix M; turn it by sign * 15 degrees\n"
     "about the world's axis `axis`."},
    {"matrix_to_gl", "const cglab_mat4* orientation, float gl_matrix[16]",
     "Assignment 2, helicopters 2 and 3: the 16 floats glMultMatrixf is given for the matrix M\n"
     "(OpenGL reads them column by column)."},
    {"quaternion_apply", "double q[4], int axis, int sign",
     "Assignment 2, helicopter 4: the orientation is a unit quaternion q = {w, x, y, z}; turn it by\n"
     "sign * 15 degrees about its local axis `axis`, as helicopter 2 turns (the update quaternion\n"
     "is (cos 7.5, +-sin 7.5 * axis))."},
    {"quaternion_to_rotate", "const double q[4], double* angle_deg, double axis[3]",
     "Assignment 2, helicopter 4: the glRotatef arguments for q: its angle in degrees and its axis."},
};

const std::vector<ExerciseFunction> kFlight = {
    {"follow_camera", "const cglab_camera* camera, const cglab_mat4* pose, cglab_mat4* C, cglab_mat4* T",
     "Assignment 3 Part I: the follow camera. The camera with respect to the helicopter is\n"
     "C = Rd Re Td: Td a translation by the distance along z, Re a rotation about x by -elevation\n"
     "(a positive elevation raises the camera), Rd a rotation about y by the azimuth. The camera\n"
     "translates with the helicopter but does not rotate with it: T, the frame it hangs from, is a\n"
     "translation to the helicopter's position (the last column of *pose); when camera->chase is\n"
     "1, T is the whole pose. (The viewing matrix is then (T C)^-1.)"},
    {"shadow_matrix", "const cglab_vec3* light, double ground_y, cglab_mat4* shadow",
     "Assignment 3 Part II: the matrix that projects points from the point light onto the ground\n"
     "plane y = ground_y (added to the modelview to draw the shadows)."},
};

const std::vector<ExerciseFunction> kRaytrace = {
    {"intersect_sphere", "const cglab_ray* ray, const cglab_sphere* sphere, int* hit, double* t",
     "Assignment 4: where the ray p(t) = origin + t d first meets the sphere |p - c| = r for t > 0:\n"
     "*hit = 1 and *t, else *hit = 0 (the ray may start inside)."},
    {"intersect_plane", "const cglab_ray* ray, const cglab_plane* plane, int* hit, double* t",
     "Assignment 4: where the ray meets the plane n . p = offset for t > 0 (a ray parallel to it misses)."},
    {"intersect_triangle", "const cglab_ray* ray, const cglab_triangle* triangle, int* hit, double* t",
     "Assignment 4: where the ray meets the triangle (either side) for t > 0."},
    {"illuminate", "const cglab_shading* shading, cglab_vec3* color",
     "Assignment 4: the illumination equation at a surface point, with shadows:\n"
     "color = ka Ia + sum over the lights that no object hides of Il (kd max(0, N.L) + ks max(0, R.V)^n),\n"
     "L the unit vector to the light, R = 2 (N.L) N - L, the specular term only where N.L > 0,\n"
     "products per channel. A light counts only if no sphere, plane or triangle lies between the\n"
     "point and the light (a shadow ray; start it a little off the surface against acne)."},
    {"reflect", "const cglab_vec3* d, const cglab_vec3* n, cglab_vec3* reflected",
     "Assignment 4: the mirror direction of the unit incoming direction d at the unit normal n."},
    {"refract", "const cglab_vec3* d, const cglab_vec3* n, double eta, int* total_internal, cglab_vec3* refracted",
     "Assignment 4: the refracted direction by Snell's law, eta = n1/n2, for the unit incoming\n"
     "direction d and the unit normal n facing against it; *total_internal = 1 when there is none."},
};

const std::vector<ExerciseFunction> kParticles = {
    {"euler_step", "const cglab_particle_parameters* parameters, cglab_particle* particle",
     "Assignment 5 Part I: one explicit Euler step. From the old state, the acceleration is\n"
     "a = k1 d / r^2 - (k2 / m) (v - v_wind), d the unit vector from p to the attractor and r its\n"
     "distance; then p <- p + dt v and v <- v + dt a (both from the old p and v)."},
    {"bounce", "const cglab_particle_parameters* parameters, cglab_particle* particle",
     "Assignment 5 Part I: obstacles. For each obstacle in order, where |p - c| < R and v . n < 0\n"
     "(n the unit vector (p - c)/|p - c|): v_n = (v . n) n, v_t = v - v_n, v <- v_t - c v_n with c the\n"
     "restitution; p is unchanged."},
    {"bezier_samples", "const double* geometry, int dimension, int steps, double* samples",
     "Assignment 5 Part II: sample one cubic Bezier segment Q(t) = [t^3 t^2 t 1] M_B G_B, G_B the four\n"
     "rows P1..P4 of `dimension` values in `geometry`, at t = j / steps, j = 0 .. steps, into\n"
     "samples (row j at samples[j * dimension]), by forward differences (textbook 11.2.9): from the\n"
     "monomial coefficients a, b, c, d and delta = 1/steps, f0 = d, df = a delta^3 + b delta^2 + c delta,\n"
     "d2f = 6 a delta^3 + 2 b delta^2, d3f = 6 a delta^3; each step f += df, df += d2f, d2f += d3f."},
};

}  // namespace

const std::vector<Lab>& all_labs() {
  static const std::vector<Lab> labs = {Lab::raster, Lab::rotations, Lab::flight, Lab::raytrace, Lab::particles};
  return labs;
}

const char* lab_name(Lab lab) {
  switch (lab) {
    case Lab::raster:
      return "raster";
    case Lab::rotations:
      return "rotations";
    case Lab::flight:
      return "flight";
    case Lab::raytrace:
      return "raytrace";
    case Lab::particles:
      return "particles";
  }
  return "?";
}

const char* lab_assignment(Lab lab) {
  switch (lab) {
    case Lab::raster:
      return "Assignment 1: scan conversion";
    case Lab::rotations:
      return "Assignment 2: rotations";
    case Lab::flight:
      return "Assignment 3: the follow camera and shadows";
    case Lab::raytrace:
      return "Assignment 4: ray casting";
    case Lab::particles:
      return "Assignment 5: particles and Bezier curves";
  }
  return "?";
}

std::optional<Lab> parse_lab(std::string_view name) {
  for (Lab lab : all_labs())
    if (name == lab_name(lab)) return lab;
  return std::nullopt;
}

std::string lab_names() {
  std::string names;
  for (Lab lab : all_labs()) names += std::string(names.empty() ? "" : " ") + lab_name(lab);
  return names;
}

const std::vector<ExerciseFunction>& exercise_functions(Lab lab) {
  switch (lab) {
    case Lab::raster:
      return kRaster;
    case Lab::rotations:
      return kRotations;
    case Lab::flight:
      return kFlight;
    case Lab::raytrace:
      return kRaytrace;
    case Lab::particles:
      return kParticles;
  }
  return kRaster;
}

int function_index(Lab lab, std::string_view name) {
  const auto& functions = exercise_functions(lab);
  for (std::size_t i = 0; i < functions.size(); ++i)
    if (name == functions[i].name) return static_cast<int>(i);
  throw Error("exercise: " + std::string(lab_name(lab)) + " has no function '" + std::string(name) + "'");
}

}  // namespace cglab::exercise
