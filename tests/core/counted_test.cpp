// counted(): a count and its noun agree in number ("1 triangle", "2 triangles", "0 particles").
#include "core/counted.h"

#include <gtest/gtest.h>

namespace cglab {
namespace {

TEST(Counted, OneIsSingularEveryOtherCountPlural) {
  EXPECT_EQ(counted(1, "triangle"), "1 triangle");
  EXPECT_EQ(counted(2, "triangle"), "2 triangles");
  EXPECT_EQ(counted(0, "particle"), "0 particles");
  EXPECT_EQ(counted(std::size_t{1}, "step"), "1 step");
  EXPECT_EQ(counted(1000000u, "ray"), "1000000 rays");
  EXPECT_EQ(counted(-1, "degree"), "-1 degree");
  EXPECT_EQ(counted(3, "vertex", "vertices"), "3 vertices");
  EXPECT_EQ(counted(1, "vertex", "vertices"), "1 vertex");
}

}  // namespace
}  // namespace cglab
