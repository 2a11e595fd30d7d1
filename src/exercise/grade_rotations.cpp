// The rotations battery (Assignment 2): a sequence of ±15° inputs is applied by the student's
// function of one scheme and by cglab's orientation of that scheme (rotations/*_orientation.h);
// after every input the stored state must agree to 1e-6, and at the end the matrix GL is given
// (the composed glRotatef calls, glMultMatrixf's column-major floats, the quaternion's
// glRotatef) must agree to 1e-6. The report names the first input whose state departs.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "exercise/grader.h"
#include "exercise/rotations_exercise.h"
#include "rotations/euler_orientation.h"
#include "rotations/local_matrix_orientation.h"
#include "rotations/quaternion_orientation.h"
#include "rotations/world_matrix_orientation.h"

namespace cglab::exercise {
namespace {

using rotations::RotationInput;

constexpr double kTolerance = kRotationTolerance;

std::string sequence_text(const std::vector<RotationInput>& inputs) {
  std::string out;
  for (const auto& input : inputs) out += (out.empty() ? "" : " ") + input.name();
  return out;
}

// The matrix GL ends up with from the student's GL function for this state (all in math order).
Mat4d student_gl_matrix(StudentCalls& student, const std::string& scheme, const std::vector<double>& state) {
  return gl_matrix_from_answer(scheme, student.call(rotation_gl_function(scheme), state));
}

void check_sequence(StudentCalls& student, const std::string& scheme, const std::vector<RotationInput>& inputs) {
  auto reference = make_orientation(scheme);
  std::vector<double> state = rotation_state(*reference);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    state = student.call(rotation_apply_function(scheme), rotation_apply_arguments(state, inputs[k]));
    reference->apply(inputs[k]);
    const std::string mismatch = rotation_state_mismatch(scheme, state, rotation_state(*reference));
    if (!mismatch.empty())
      throw CaseFailure{scheme + ": after input " + std::to_string(k + 1) + " (" + inputs[k].name() + ") of " +
                        sequence_text(inputs) + ", " + mismatch};
  }
  const Mat4d want = rotations::compose(reference->modeling_calls(Vec3d{}));
  const std::string mismatch = matrix_mismatch(student_gl_matrix(student, scheme, state), want, kTolerance);
  if (!mismatch.empty())
    throw CaseFailure{scheme + ": after " + sequence_text(inputs) +
                      " the states agree, but the matrix GL is given has " + mismatch};
}

void add_sequence(std::vector<GradeCase>& cases, std::string name, const std::string& scheme,
                  std::vector<RotationInput> inputs) {
  cases.push_back({std::move(name), 1, [scheme, inputs](StudentCalls& s) { check_sequence(s, scheme, inputs); }});
}

std::vector<RotationInput> parse_sequence(const std::string& text) {
  std::vector<RotationInput> inputs;
  for (auto token : split_tokens(text)) inputs.push_back(*rotations::parse_input(token));
  return inputs;
}

// The matrix GL is given for one state alone (no inputs): an arbitrary state of the scheme.
void check_gl_only(StudentCalls& student, const std::string& scheme, const std::vector<double>& state) {
  Mat4d want;
  if (scheme == "euler") {
    rotations::EulerOrientation e;
    e.set_angles_degrees({state[0], state[1], state[2]});
    want = rotations::compose(e.modeling_calls(Vec3d{}));
  } else if (scheme == "quaternion") {
    rotations::QuaternionOrientation q;
    q.set_quaternion(Quatd{state[0], state[1], state[2], state[3]});
    want = Mat4d::from_linear(q.rotation());
  } else {
    want = get_matrix(state, 0);  // glMultMatrixf(M) multiplies M itself onto the modelview
  }
  const std::string mismatch = matrix_mismatch(student_gl_matrix(student, scheme, state), want, kTolerance);
  if (!mismatch.empty())
    throw CaseFailure{scheme + ": for the state " + vector_text(state.data(), int(state.size())) +
                      " the matrix GL is given has " + mismatch};
}

void add_gl_only(std::vector<GradeCase>& cases, std::string name, const std::string& scheme,
                 std::vector<double> state) {
  cases.push_back({std::move(name), 1, [scheme, state](StudentCalls& s) { check_gl_only(s, scheme, state); }});
}

void spec_cases(std::vector<GradeCase>& cases) {
  const char* sequences[][2] = {
      {"one input", "+X"},
      {"the contract's example", "+X +Y -Z"},
      {"every input once", "+X -Y +Z -X +Y -Z"},
      {"toward gimbal lock", "+Y +Y +Y +Y +Y +Y +X +Z"},
      {"a full turn about X", "+X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X +X"},
  };
  for (const std::string& scheme : rotation_schemes())
    for (const auto& s : sequences)
      add_sequence(cases, std::string(scheme) + ": " + s[1] + " (" + s[0] + ")", scheme, parse_sequence(s[1]));
}

void random_cases(std::vector<GradeCase>& cases, Rng& rng) {
  const auto& inputs = rotations::all_inputs();
  for (const std::string& scheme : rotation_schemes()) {
    for (int i = 1; i <= 3; ++i) {
      std::vector<RotationInput> sequence;
      for (int k = 0; k < 12; ++k) sequence.push_back(inputs[std::size_t(rng.integer(0, 5))]);
      add_sequence(cases, std::string(scheme) + ": random sequence " + std::to_string(i), scheme, sequence);
    }
  }
  for (int i = 1; i <= 2; ++i) {
    add_gl_only(cases, "euler: random angles " + std::to_string(i), "euler",
                {rng.uniform(-180, 180), rng.uniform(-180, 180), rng.uniform(-180, 180)});
    Quatd q{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    q = normalize(q);
    add_gl_only(cases, "quaternion: random quaternion " + std::to_string(i), "quaternion", {q.w, q.x, q.y, q.z});
    std::vector<double> m;
    put_matrix(m, rotation_axis_angle(Vec3d{rng.uniform(-1, 1), rng.uniform(-1, 1), 1.0}, rng.uniform(-3, 3)));
    add_gl_only(cases, "local-matrix: random matrix " + std::to_string(i), "local-matrix", m);
  }
}

bool file_case(std::vector<GradeCase>& cases, const CaseLine& line) {
  const std::string keyword(line.keyword());
  if (keyword == "sequence") {
    if (line.count < 2) line.expect(3, "sequence SCHEME INPUT...");
    const std::string scheme(line.line.tokens[1]);
    std::vector<std::string> schemes;
    if (scheme == "all")
      schemes = rotation_schemes();
    else if (scheme == "euler" || scheme == "local-matrix" || scheme == "world-matrix" || scheme == "quaternion")
      schemes = {scheme};
    else
      line.input.fail(line.line.number, "unknown scheme " + quote_token(scheme) +
                                            " (expected: euler local-matrix world-matrix quaternion all)");
    std::vector<RotationInput> inputs;
    for (std::size_t i = 2; i < line.count; ++i) {
      const auto input = rotations::parse_input(line.line.tokens[i]);
      if (!input)
        line.input.fail(line.line.number,
                        "expected an input +X -X +Y -Y +Z -Z, found " + quote_token(line.line.tokens[i]));
      inputs.push_back(*input);
    }
    for (const auto& s : schemes) add_sequence(cases, line.where() + " " + s + ": " + sequence_text(inputs), s, inputs);
    return true;
  }
  if (keyword == "euler-matrix") {
    line.expect(4, "euler-matrix X_DEG Y_DEG Z_DEG");
    add_gl_only(cases, line.where() + " euler-matrix", "euler", {line.number(1), line.number(2), line.number(3)});
    return true;
  }
  if (keyword == "quaternion-rotate") {
    line.expect(5, "quaternion-rotate W X Y Z");
    Quatd q{line.number(1), line.number(2), line.number(3), line.number(4)};
    if (norm(q) < 1e-9) line.input.fail(line.line.number, "the quaternion is zero");
    q = normalize(q);
    add_gl_only(cases, line.where() + " quaternion-rotate", "quaternion", {q.w, q.x, q.y, q.z});
    return true;
  }
  if (keyword == "matrix-to-gl") {
    line.expect(17, "matrix-to-gl M00 M01 M02 M03 M10 ... M33 (row by row)");
    std::vector<double> m;
    for (std::size_t i = 1; i <= 16; ++i) m.push_back(line.number(i));
    add_gl_only(cases, line.where() + " matrix-to-gl", "local-matrix", m);
    return true;
  }
  return false;
}

}  // namespace

const LabBattery& rotations_battery() {
  static const LabBattery battery{spec_cases, random_cases, file_case,
                                  "sequence euler-matrix quaternion-rotate matrix-to-gl"};
  return battery;
}

}  // namespace cglab::exercise
