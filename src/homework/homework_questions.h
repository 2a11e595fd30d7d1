// The written homework's questions without their answers (issue 18 item 5, `cglab homework
// --questions`, for instructors): the spec's wording ("CMPS 415/515, Fall 2006, Written Homework"),
// its formulas written out in plain text. The vertices printed are the ones solve() uses.
#pragma once

#include <string>

namespace cglab::homework {

std::string questions_text();

}  // namespace cglab::homework
