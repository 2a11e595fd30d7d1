// The labs' status lines say their counts in the right number: "1 triangle", "2 triangles",
// "1 input" — from the lab's own model, as the window's overlay prints it.
#include <gtest/gtest.h>

#include <string>

#include "app/lab_registry.h"
#include "app/lab_session.h"

namespace cglab {
namespace {

std::string status_after(const std::string& lab, const std::string& input) {
  auto model = create_lab_model(lab);
  if (!input.empty()) model->controls().invoke_all(input);
  return model->status();
}

TEST(StatusNumber, CountsAgreeWithTheirNouns) {
  EXPECT_EQ(status_after("raster", "random").rfind("1 triangle,", 0), 0u) << status_after("raster", "random");
  EXPECT_EQ(status_after("raster", "random random").rfind("2 triangles,", 0), 0u);
  EXPECT_EQ(status_after("raster", "").rfind("0 triangles,", 0), 0u);
  EXPECT_EQ(status_after("rotations", "+X").rfind("1 input,", 0), 0u) << status_after("rotations", "+X");
  EXPECT_EQ(status_after("rotations", "+X +Y").rfind("2 inputs,", 0), 0u);
}

}  // namespace
}  // namespace cglab
