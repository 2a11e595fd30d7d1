// The ray-casting lab's Mrays/s readout (labs/raytrace): shown from the first frame, as the rate
// the tracer achieved — never below the rays of that frame divided by the frame's whole time.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "gl/headless_context.h"
#include "labs/raytrace/raytrace_lab.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

double readout(const std::string& status) {
  const auto unit = status.find(" Mrays/s");
  if (unit == std::string::npos) return -1;
  const auto start = status.rfind(' ', unit - 1);
  return std::stod(status.substr(start + 1, unit - start - 1));
}

TEST(raytrace_lab, RateReadoutIsShownFromTheFirstFrame) {
  gl::HeadlessContext context(320, 240);
  auto lab = make_raytrace_lab(test_lab_context());
  lab->setup();
  lab->controls().set("scene=spheres.scene");
  lab->controls().set("budget_ms=0");  // one whole pass per frame
  lab->controls().set("passes=4");
  ASSERT_EQ(readout(lab->status()), 0.0) << lab->status();
  const auto start = std::chrono::steady_clock::now();
  lab->update(1.0 / 60);
  const double frame_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string status = lab->status();
  // "NAME: N objects, WxH, pass P/M, R Mrays/s": exactly one pass was traced, at least one ray per
  // pixel; the readout divides by tracing time only, which lies within the frame.
  int width = 0, height = 0, pass = 0, passes = 0;
  ASSERT_EQ(std::sscanf(status.c_str(), "%*[^:]: %*u objects, %dx%d, pass %d/%d", &width, &height, &pass, &passes), 4) << status;
  EXPECT_EQ(pass, 2) << status;
  const double rate = readout(status);
  EXPECT_GT(rate, 0.0) << status;
  EXPECT_GE(rate * 1.0001, width * height / frame_seconds / 1e6) << status;
  lab->teardown();
}

}  // namespace
}  // namespace cglab
