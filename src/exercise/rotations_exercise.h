// Assignment 2's exercise on both sides of the child process (docs/exercises.md): a scheme's
// stored state as the student's functions hold it (Euler angles, a matrix row by row, a
// quaternion w x y z), which function turns it and which gives GL its matrix, and how the two
// are compared (1e-6). The grader reports the first input whose state departs; the rotations lab
// draws the student's helicopters and marks it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math/mat.h"
#include "rotations/orientation.h"

namespace cglab::exercise {

constexpr double kRotationTolerance = 1e-6;

// "euler", "local-matrix", "world-matrix", "quaternion".
const std::vector<std::string>& rotation_schemes();
std::unique_ptr<rotations::Orientation> make_orientation(const std::string& scheme);
std::vector<double> rotation_state(const rotations::Orientation& orientation);
const char* rotation_apply_function(const std::string& scheme);
const char* rotation_gl_function(const std::string& scheme);
// The apply function's arguments: the state, the input's axis and sign.
std::vector<double> rotation_apply_arguments(std::vector<double> state, const rotations::RotationInput& input);
// The modeling matrix (mathematical order) GL ends up with from the GL function's answer.
Mat4d gl_matrix_from_answer(const std::string& scheme, const std::vector<double>& answer);
// Empty when the states agree; else "the angles are …, the rule gives …" (or the matrix element).
std::string rotation_state_mismatch(const std::string& scheme, const std::vector<double>& student,
                                    const std::vector<double>& reference);

}  // namespace cglab::exercise
