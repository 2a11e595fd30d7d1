// The written homework's questions without their answers (`cglab homework
// --questions`, for instructors): the spec's wording ("CMPS 415/515, Fall 2006, Written Homework"),
// its formulas written out in plain text. The vertices printed are the ones solve() uses.
#pragma once

#include <array>
#include <string>

#include "homework/homework.h"

namespace cglab::homework {

// The title, the triangle's vertices and the nine questions.
std::string questions_text();
// Question k (1–9) as questions_text words it, at index k−1: "k) ...", its further lines indented.
std::array<std::string, kQuestionCount> questions();

}  // namespace cglab::homework
