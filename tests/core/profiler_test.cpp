// core/profiler.h: sections keep their first-run order, a frame's total is the sum of its adds,
// the mean follows the 1/16 exponential rule, a section absent from a frame keeps its last value.
#include "core/profiler.h"

#include <gtest/gtest.h>

#include <thread>

namespace cglab {
namespace {

TEST(Profiler, SumsAFramesAddsAndAveragesOverFrames) {
  Profiler profiler;
  profiler.set_enabled(true);
  profiler.add("step", 2.0);
  profiler.add("draw", 1.0);
  profiler.add("step", 3.0);
  profiler.end_frame();
  ASSERT_EQ(profiler.sections().size(), 2u);
  EXPECT_EQ(profiler.sections()[0].name, "step");
  EXPECT_DOUBLE_EQ(profiler.find("step")->last_ms, 5.0);
  EXPECT_DOUBLE_EQ(profiler.find("step")->mean_ms, 5.0);
  profiler.add("step", 21.0);
  profiler.end_frame();
  EXPECT_DOUBLE_EQ(profiler.find("step")->last_ms, 21.0);
  EXPECT_DOUBLE_EQ(profiler.find("step")->mean_ms, 5.0 + (21.0 - 5.0) / 16.0);
  EXPECT_EQ(profiler.find("step")->frames, 2);
  EXPECT_DOUBLE_EQ(profiler.find("draw")->last_ms, 1.0);  // did not run in frame 2
  EXPECT_EQ(profiler.find("draw")->frames, 1);
  EXPECT_EQ(profiler.find("nothing"), nullptr);
}

TEST(Profiler, ScopeTimesOnlyWhenEnabled) {
  Profiler profiler;
  { Profiler::Scope scope(&profiler, "off"); }
  { Profiler::Scope scope(nullptr, "null"); }
  EXPECT_TRUE(profiler.sections().empty());
  profiler.set_enabled(true);
  {
    Profiler::Scope scope(&profiler, "sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  profiler.end_frame();
  ASSERT_NE(profiler.find("sleep"), nullptr);
  EXPECT_GE(profiler.find("sleep")->last_ms, 4.5);
  EXPECT_LT(profiler.find("sleep")->last_ms, 5000.0);
}

}  // namespace
}  // namespace cglab
