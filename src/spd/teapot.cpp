// SPD "teapot", written by us from Eric Haines' description in the Standard Procedural
// Databases (SPD 3.14, public domain): the Utah teapot's 32 Bézier patches (spd/teapot_patches.h),
// each cut into size × size quadrilaterals of two smooth-shaded triangles (pp), sitting on a
// size × size checkerboard, two lights. Triangles with two corners on the lid's or the base's
// cusp are degenerate and left out; at a cusp corner the normal is the axis (the surface normal
// is undefined there). Evaluation is by the power basis, M·G·Mᵀ, in SPD's order of arithmetic so
// the default size prints as SPD's own teapot.nff (size factor 12) does, number for number.
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "spd/generators.h"
#include "spd/teapot_patches.h"

namespace cglab::spd {
namespace {

using Matrix4 = std::array<std::array<double, 4>, 4>;
using Row4 = std::array<double, 4>;

// The cubic Bézier basis in power form (symmetric, so it is its own transpose).
constexpr Matrix4 bezier_basis = {
    {{-1.0, 3.0, -3.0, 1.0}, {3.0, -6.0, 3.0, 0.0}, {-3.0, 3.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}}};

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 product{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      product[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
  return product;
}

Matrix4 transpose(const Matrix4& m) {
  Matrix4 t{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) t[j][i] = m[i][j];
  return t;
}

Row4 row_times(const Row4& v, const Matrix4& m) {
  Row4 r{};
  for (int j = 0; j < 4; ++j) r[j] = v[0] * m[0][j] + v[1] * m[1][j] + v[2] * m[2][j] + v[3] * m[3][j];
  return r;
}

double dot(const Row4& a, const Row4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

// (u³, u², u, 1) and its derivative (3u², 2u, 1, 0), built by repeated multiplication as SPD does.
void power_rows(double u, Row4& powers, Row4& derivative) {
  double value = 1.0, derivative_value = 1.0;
  for (int p = 3; p >= 0; --p) {
    powers[p] = value;
    value *= u;
    if (p == 3) {
      derivative[p] = 0.0;
    } else {
      derivative[p] = derivative_value * static_cast<double>(3 - p);
      derivative_value *= u;
    }
  }
}

// One patch in power form: for each coordinate, p(s, t) = S · C · Tᵀ with C = M · G · Mᵀ.
struct PowerPatch {
  std::array<Matrix4, 3> coefficients;
};

PowerPatch power_patch(int patch) {
  const Matrix4 basis_transpose = transpose(bezier_basis);
  PowerPatch result;
  for (int axis = 0; axis < 3; ++axis) {
    Matrix4 geometry{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) geometry[r][c] = teapot::vertices[teapot::patches[patch][r][c]][axis];
    result.coefficients[axis] = multiply(multiply(bezier_basis, geometry), basis_transpose);
  }
  return result;
}

struct SurfacePoint {
  Vec3d position, normal;
};

SurfacePoint evaluate(const PowerPatch& patch, double s, double t) {
  Row4 s_powers, s_derivative, t_powers, t_derivative;
  power_rows(s, s_powers, s_derivative);
  power_rows(t, t_powers, t_derivative);
  Vec3d position, along_s, along_t;
  for (int axis = 0; axis < 3; ++axis) {
    const Row4 s_row = row_times(s_powers, patch.coefficients[axis]);
    position[axis] = dot(s_row, t_powers);
    along_s[axis] = dot(row_times(s_derivative, patch.coefficients[axis]), t_powers);
    along_t[axis] = dot(s_row, t_derivative);
  }
  // ∂p/∂t × ∂p/∂s points out of the teapot for the patches' orientation.
  Vec3d normal{along_t.y * along_s.z - along_t.z * along_s.y, along_t.z * along_s.x - along_t.x * along_s.z,
               along_t.x * along_s.y - along_t.y * along_s.x};
  const double length = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
  if (length > 0.0) normal = {normal.x / length, normal.y / length, normal.z / length};
  return {position, normal};
}

// The lid's knob tip and the base's centre are cusps (a whole row of control points at one point).
// A triangle with two corners there is degenerate: false. With one, that corner's normal becomes
// the axis, up at the lid, down at the base.
bool repair_cusp(std::array<SurfacePoint, 3>& triangle) {
  constexpr double tolerance = 0.0001;
  int cusp_corners = 0;
  int cusp = 0;
  for (int i = 2; i >= 0; --i) {
    if (std::fabs(triangle[i].position.x) <= tolerance && std::fabs(triangle[i].position.y) <= tolerance) {
      ++cusp_corners;
      cusp = i;
    }
  }
  if (cusp_corners > 1) return false;
  if (cusp_corners == 1) triangle[cusp].normal = {0.0, 0.0, triangle[cusp].position.z > 1.5 ? 1.0 : -1.0};
  return true;
}

void write_teapot_patches(NffWriter& out, int size) {
  Surface porcelain;
  porcelain.color = {1.0, 0.5, 0.1};
  porcelain.kd = 0.75;
  porcelain.ks = 0.25;
  porcelain.shine = phong_exponent(37.0);
  porcelain.ior = 0.0;
  out.surface(porcelain);

  const double steps = static_cast<double>(size);
  for (int patch = 0; patch < teapot::patch_count; ++patch) {
    const PowerPatch power = power_patch(patch);
    for (int s_step = 0; s_step < size; ++s_step) {
      for (int t_step = 0; t_step < size; ++t_step) {
        // Quadrilateral corners 0 (s, t), 1 (s, t+1), 2 (s+1, t+1), 3 (s+1, t); triangles 0-1-2
        // and 2-3-0.
        for (int half = 0; half < 2; ++half) {
          std::array<SurfacePoint, 3> triangle;
          for (int corner = 0; corner < 3; ++corner) {
            const int quad_corner = (corner + half * 2) % 4;
            const double s = static_cast<double>(s_step + (quad_corner / 2 ? 1 : 0)) / steps;
            const double t = static_cast<double>(t_step + (quad_corner % 3 ? 1 : 0)) / steps;
            triangle[corner] = evaluate(power, s, t);
          }
          if (!repair_cusp(triangle)) continue;
          const std::array<Vec3d, 3> positions = {triangle[0].position, triangle[1].position, triangle[2].position};
          const std::array<Vec3d, 3> normals = {triangle[0].normal, triangle[1].normal, triangle[2].normal};
          out.polygon_with_normals(positions, normals);
        }
      }
    }
  }
}

// The checkerboard spans [-4, 4]² in size × size squares: first the white ones, then the grey.
void write_checkerboard(NffWriter& out, int size) {
  const double steps = static_cast<double>(size);
  for (int colour = 0; colour < 2; ++colour) {
    Surface tile;
    tile.color = colour == 0 ? Vec3d{1.0, 1.0, 1.0} : Vec3d{0.5, 0.5, 0.5};
    tile.kd = 0.5;
    tile.ks = 0.5;
    tile.shine = phong_exponent(30.0);
    tile.ior = 0.0;
    out.surface(tile);
    for (int s_step = 0; s_step < size; ++s_step) {
      for (int t_step = 0; t_step < size; ++t_step) {
        const bool odd = (s_step + t_step) % 2 != 0;
        if (odd != (colour == 0)) continue;
        std::array<Vec3d, 4> square;
        for (int i = 0; i < 4; ++i) {
          square[i] = {4.0 * (2.0 * static_cast<double>(s_step + (i % 3 ? 1 : 0)) / steps - 1.0),
                       4.0 * (2.0 * static_cast<double>(t_step + (i / 2 ? 1 : 0)) / steps - 1.0), 0.0};
        }
        out.polygon(square);
      }
    }
  }
}

}  // namespace

void write_teapot(NffWriter& out, int size) {
  if (size < 1) throw Error("spd teapot: the size must be at least 1, not " + std::to_string(size));
  out.background({0.078, 0.361, 0.753});
  out.view({4.86, 7.2, 5.4}, {0, 0, 0}, {0, 0, 1}, 45.0, 1.0, 512, 512);
  out.light({-3.1, 9.8, 12.1});
  out.light({11.3, 5.1, 8.8});
  write_checkerboard(out, size);
  write_teapot_patches(out, size);
}

}  // namespace cglab::spd
