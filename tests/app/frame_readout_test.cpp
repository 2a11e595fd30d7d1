// The window's readout (app/frame_readout.h): fps and ms/frame come from the same frames, so
// 1000 / fps is their mean frame time and their work never exceeds it; old frames leave the
// window. Checked against sums computed here.
#include <gtest/gtest.h>

#include <cmath>

#include "app/frame_readout.h"

namespace cglab {
namespace {

TEST(FrameReadout, FpsAndMsPerFrameAgreeOverTheSameFrames) {
  FrameReadout readout;
  // 40 frames of 25 ms with 20 ms of work: one second.
  for (int i = 0; i < 40; ++i) readout.add(0.025, 20);
  EXPECT_NEAR(readout.fps(), 40.0, 1e-9);
  EXPECT_NEAR(readout.frame_ms(), 25.0, 1e-9);
  EXPECT_NEAR(readout.work_ms(), 20.0, 1e-9);
  for (int i = 0; i < 5; ++i) readout.add(0.1, 90);
  // The last second: 5 slow frames (0.5 s) and the 20 fast ones before them (0.5 s).
  EXPECT_EQ(readout.frames(), 25u);
  EXPECT_NEAR(readout.fps(), 25.0, 1e-9);
  EXPECT_NEAR(readout.frame_ms(), 40.0, 1e-9);
  EXPECT_NEAR(readout.work_ms(), (5 * 90.0 + 20 * 20.0) / 25, 1e-9);
  EXPECT_LE(readout.work_ms(), readout.frame_ms());
  readout.clear();
  EXPECT_EQ(readout.fps(), 0.0);
  readout.add(0.5, 10);  // one frame alone
  EXPECT_NEAR(readout.fps() * readout.frame_ms(), 1000.0, 1e-9);
}

}  // namespace
}  // namespace cglab
