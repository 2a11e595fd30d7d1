// See rotations_exercise.h.
#include "exercise/rotations_exercise.h"

#include "exercise/grader.h"
#include "rotations/euler_orientation.h"
#include "rotations/local_matrix_orientation.h"
#include "rotations/quaternion_orientation.h"
#include "rotations/world_matrix_orientation.h"

namespace cglab::exercise {

const std::vector<std::string>& rotation_schemes() {
  static const std::vector<std::string> schemes = {"euler", "local-matrix", "world-matrix", "quaternion"};
  return schemes;
}

std::unique_ptr<rotations::Orientation> make_orientation(const std::string& scheme) {
  if (scheme == "euler") return std::make_unique<rotations::EulerOrientation>();
  if (scheme == "local-matrix") return std::make_unique<rotations::LocalMatrixOrientation>();
  if (scheme == "world-matrix") return std::make_unique<rotations::WorldMatrixOrientation>();
  return std::make_unique<rotations::QuaternionOrientation>();
}

std::vector<double> rotation_state(const rotations::Orientation& o) {
  if (auto* e = dynamic_cast<const rotations::EulerOrientation*>(&o)) {
    const Vec3d a = e->angles_degrees();
    return {a.x, a.y, a.z};
  }
  if (auto* q = dynamic_cast<const rotations::QuaternionOrientation*>(&o)) {
    const Quatd v = q->quaternion();
    return {v.w, v.x, v.y, v.z};
  }
  std::vector<double> m;
  put_matrix(m, dynamic_cast<const rotations::MatrixOrientation&>(o).matrix());
  return m;
}

const char* rotation_apply_function(const std::string& scheme) {
  if (scheme == "euler") return "euler_apply";
  if (scheme == "local-matrix") return "local_matrix_apply";
  if (scheme == "world-matrix") return "world_matrix_apply";
  return "quaternion_apply";
}

const char* rotation_gl_function(const std::string& scheme) {
  if (scheme == "euler") return "euler_matrix";
  if (scheme == "quaternion") return "quaternion_to_rotate";
  return "matrix_to_gl";
}

std::vector<double> rotation_apply_arguments(std::vector<double> state, const rotations::RotationInput& input) {
  state.push_back(double(static_cast<int>(input.axis)));
  state.push_back(double(input.sign));
  return state;
}

Mat4d gl_matrix_from_answer(const std::string& scheme, const std::vector<double>& answer) {
  if (scheme == "euler") return get_matrix(answer, 0);
  if (answer.size() < (scheme == "quaternion" ? 4u : 16u)) throw Error("exercise: a short answer");
  if (scheme == "quaternion")  // glRotatef(angle, axis)
    return rotations::GlCall::rotate(answer[0], Vec3d{answer[1], answer[2], answer[3]}).effect();
  return Mat4d::from_column_major(answer.data());  // glMultMatrixf reads the floats column by column
}

std::string rotation_state_mismatch(const std::string& scheme, const std::vector<double>& got,
                                    const std::vector<double>& want) {
  bool same = got.size() == want.size();
  for (std::size_t i = 0; same && i < got.size(); ++i) same = close_enough(got[i], want[i], kRotationTolerance);
  if (same) return {};
  if (scheme == "local-matrix" || scheme == "world-matrix")
    return "the matrix's " + matrix_mismatch(get_matrix(got, 0), get_matrix(want, 0), kRotationTolerance);
  const char* what = scheme == "euler" ? "the angles are " : "q is ";
  return what + vector_text(got.data(), int(got.size())) + ", the rule gives " +
         vector_text(want.data(), int(want.size()));
}

}  // namespace cglab::exercise
