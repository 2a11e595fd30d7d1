// The launcher's student library (app/student_choice.h), through the actions the launcher's
// button and file chooser invoke: a missing file is refused with --student's words and changes
// nothing; a library chosen opens the ray-casting lab with it (the model then traces with the
// student's functions); a lab that runs no student's code opens without it, with --student's
// message; "no student library" goes back to cglab's code.
#include <gtest/gtest.h>

#include <string>

#include "app/lab_session.h"
#include "app/student_choice.h"
#include "exercise/student_library.h"
#include "labs/raytrace/model/raytrace_model.h"
#include "student_context.h"

namespace cglab {
namespace {

TEST(StudentChoice, TheChooserOffersSharedLibraries) {
  StudentChoice choice;
  const Action* action = choice.controls().find_action("student-library");
  ASSERT_NE(action, nullptr);
  EXPECT_TRUE(action->file_input);
  EXPECT_EQ(action->extensions, std::vector<std::string>{".so"});
  EXPECT_EQ(action->label, "Student library...");
}

TEST(StudentChoice, AMissingFileIsRefusedAsStudentRefusesIt) {
  StudentChoice choice;
  try {
    choice.controls().invoke("student-library:/no/such/libmine.so");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "Student library /no/such/libmine.so: no such file");
  }
  EXPECT_TRUE(choice.library().empty());
  EXPECT_EQ(*student_file_problem("/no/such/libmine.so"), "/no/such/libmine.so: no such file");
}

TEST(StudentChoice, AChosenLibraryOpensTheLabWithIt) {
  const std::string library = student_context("libstudent_raytrace_0.so").student_library;
  StudentChoice choice;
  choice.controls().invoke("student-library:" + library);
  EXPECT_EQ(choice.library(), library);
  std::string refusal;
  LabContext context = choice.context_for("raytrace", test_lab_context(), &refusal);
  EXPECT_TRUE(refusal.empty()) << refusal;
  EXPECT_EQ(context.student_library, library);
  EXPECT_EQ(context.student_runner, exercise::default_runner_path());
  // What the launcher's host makes of that context: the lab with the student's functions.
  context.student_runner = CGLAB_RUNNER;  // the test binary has no runner beside it
  RaytraceModel model(context);
  model.set_offline(true);
  model.controls().set("scale", "10");
  model.update(0);
  ASSERT_NE(model.student(), nullptr);
  ASSERT_TRUE(model.student()->done());
  EXPECT_EQ(model.student()->notes().front(), "intersect_sphere: yours");

  // A lab that runs no student's code opens without it, saying why as --student would.
  const LabContext homework = choice.context_for("homework", test_lab_context(), &refusal);
  EXPECT_TRUE(homework.student_library.empty());
  EXPECT_EQ(refusal, "Student library: " + *student_lab_problem("homework"));
  EXPECT_NE(refusal.find("the homework lab does not run students' code yet; grade it with 'cglab grade homework"),
            std::string::npos);

  choice.controls().invoke("no-student-library");
  EXPECT_TRUE(choice.library().empty());
  EXPECT_TRUE(choice.context_for("raytrace", test_lab_context(), nullptr).student_library.empty());
}

}  // namespace
}  // namespace cglab
