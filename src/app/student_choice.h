// The launcher's student library (docs/exercises.md "Running the lab with your code"): a
// "Student library..." button opens the project's file chooser (labs/file_chooser.cpp) on .so
// files; the library chosen there is checked as --student checks it (app/lab_session.h), and the
// labs opened from the launcher then run it, with --student's message for a lab that runs no
// student's code. GL- and ImGui-free: the launcher draws the button and the chooser over
// controls(), a test invokes the same actions.
#pragma once

#include <string>

#include "core/controls.h"
#include "labs/lab_context.h"

namespace cglab {

class StudentChoice {
 public:
  StudentChoice();
  // student-library:PATH (the chooser's action, .so files) and no-student-library.
  Controls& controls() { return controls_; }
  // The library chosen (empty: none) and what the last choice said (a refusal, or "uses …").
  const std::string& library() const { return library_; }
  const std::string& message() const { return message_; }
  // The context to open `lab` with: `base` with the chosen library, or `base` alone (and
  // `*refusal` set to --student's message) when `lab` runs no student's code.
  LabContext context_for(const std::string& lab, LabContext base, std::string* refusal) const;

 private:
  void choose(const std::string& path);
  Controls controls_;
  std::string library_, message_;
};

}  // namespace cglab
