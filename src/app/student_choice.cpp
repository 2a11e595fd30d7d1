// See student_choice.h.
#include "app/student_choice.h"

#include "app/lab_session.h"
#include "core/error.h"

namespace cglab {

StudentChoice::StudentChoice() {
  controls_
      .action_with_argument("student-library", "PATH",
                            "run the labs opened from here with a student's library (as --student LIB.so)",
                            [this](std::string_view path) { choose(std::string(path)); })
      .reads_file()
      .file_chooser({".so"})
      .labelled("Student library...");
  controls_.action("no-student-library", "", "open the labs without a student's library", [this] {
    library_.clear();
    message_ = "no student library: the labs run cglab's own code";
  });
}

void StudentChoice::choose(const std::string& path) {
  if (auto problem = student_file_problem(path)) {
    message_ = "Student library " + *problem;
    throw Error(message_);  // the chooser shows it and stays open
  }
  library_ = path;
  message_ = "Student library " + path + ": the labs that run students' code use it";
}

LabContext StudentChoice::context_for(const std::string& lab, LabContext base, std::string* refusal) const {
  if (library_.empty()) return base;
  if (auto problem = student_lab_problem(lab)) {
    if (refusal) *refusal = "Student library: " + *problem;
    return base;
  }
  return with_student_library(std::move(base), library_);
}

}  // namespace cglab
