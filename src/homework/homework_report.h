// The two presentations of the homework's Solution: the worked text a student can follow
// (`cglab homework`) and the machine-readable object of docs/reference.md (`cglab homework --json`).
#pragma once

#include <array>
#include <string>

#include "homework/homework.h"

namespace cglab::homework {

// Questions 1–9 (7 a–e included) with their steps; every number printed comes from `s`.
std::string worked_text(const Solution& s);
// The same, one question at a time: answer k−1 is question k's block of worked_text (its heading
// "k) ..." first, a blank line after), so worked_text is a title and these nine in order.
std::array<std::string, kQuestionCount> worked_answers(const Solution& s);

// One JSON object with exactly the contract's keys: vA, vB, len_vA, len_vB, n, dot_n_vA, dot_n_vB,
// n_unit, vA_unit, vB_unit, T, translated, rotation {matrix, xyz_fixed_deg, axis, angle_deg,
// expmap, quaternion}, rotated, rotate_then_translate. Numbers %.17g, angles in degrees except the
// exponential map (radians), matrices nested row-major.
std::string to_json(const Solution& s);

}  // namespace cglab::homework
