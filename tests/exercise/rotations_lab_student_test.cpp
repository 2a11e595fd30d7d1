// The rotations lab with a student's library (docs/exercises.md): a correct student's helicopters
// are drawn with the student's matrices and agree; one that turns the local-matrix helicopter
// about the world's axes departs at the first input that is not about the same axis as the one
// before, and the difference view adds cglab's calls for that helicopter only.
#include <gtest/gtest.h>

#include <string>

#include "labs/rotations/model/rotations_model.h"
#include "student_context.h"

namespace cglab {
namespace {

TEST(RotationsLabStudent, ACorrectStudentsHelicoptersAreDrawnWithItsMatricesAndAgree) {
  RotationsModel model(student_context("libstudent_rotations_0.so"));
  model.controls().invoke_all("+X +Y -Z +Y");
  model.update(0);
  EXPECT_FALSE(model.divergence());
  ASSERT_EQ(model.student_notes().size(), 4u);
  for (const auto& note : model.student_notes()) EXPECT_NE(note.find(": yours"), std::string::npos) << note;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto calls = model.display_calls(i);
    ASSERT_EQ(calls.size(), 2u);  // glTranslatef(position), glMultMatrixf(the student's matrix)
    EXPECT_EQ(calls[1].op, rotations::GlCall::Op::MultMatrix);
    const Mat4d drawn = rotations::compose(calls), rule = rotations::compose(model.fleet().modeling_calls(i));
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(drawn(r, c), rule(r, c), 1e-6) << i;
  }
  model.controls().set("view=difference");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(model.reference_calls_where_different(i).empty());
}

TEST(RotationsLabStudent, WorldForLocalAxesDepartsAtTheSecondAxis) {
  RotationsModel model(student_context("libstudent_rotations_1.so"));
  model.controls().invoke_all("+X +X +Y");
  model.update(0);
  ASSERT_TRUE(model.divergence());
  EXPECT_EQ(model.divergence()->step, 3u);  // +X +X commute with themselves; +Y is the first that tells
  EXPECT_EQ(model.divergence()->scheme, "local-matrix");
  EXPECT_NE(model.divergence()->message.find("local-matrix: after input 3 (+Y), the matrix's row"), std::string::npos)
      << model.divergence()->message;
  model.controls().set("view=difference");
  EXPECT_TRUE(model.reference_calls_where_different(0).empty());
  EXPECT_FALSE(model.reference_calls_where_different(1).empty());
  EXPECT_TRUE(model.reference_calls_where_different(2).empty());
  model.controls().set("view=reference");
  EXPECT_EQ(model.display_calls(1).size(), model.fleet().modeling_calls(1).size());
}

}  // namespace
}  // namespace cglab
