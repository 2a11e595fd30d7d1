// The LabContext the lab tests with a student's library hand a lab model: the test context with
// one of the test students (tests/exercise/students/) and the built cglab-exercise-runner.
#pragma once

#include <string>

#include "support/test_lab_context.h"

namespace cglab {

inline LabContext student_context(const std::string& library) {
  LabContext context = test_lab_context();
  context.student_library = std::string(CGLAB_STUDENT_DIR) + "/" + library;
  context.student_runner = CGLAB_RUNNER;
  return context;
}

}  // namespace cglab
