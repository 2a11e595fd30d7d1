// Parameter values survive their own formatting (found by fuzz_controls): what the panel
// shows and the recorder writes as `set KEY=VALUE` must be accepted back by --set and replay and
// give the same value — also for a value on a range bound that nine digits cannot spell (1/3).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/controls.h"

namespace cglab {
namespace {

TEST(RobustnessControls, ValuesOnAwkwardRangeBoundsRoundTrip) {
  const double third = 1.0 / 3.0, two_thirds = 2.0 / 3.0;
  double low = third, high = two_thirds, tiny = 1e-300;
  Vec3d v{third, two_thirds, third};
  Controls controls;
  controls.number("low", &low, third, two_thirds, "starts on its lower bound");
  controls.number("high", &high, third, two_thirds, "starts on its upper bound");
  controls.number("tiny", &tiny, 1e-300, 1, "a subnormal-adjacent bound");
  controls.vector3("v", &v, third, two_thirds, "components on the bounds");
  for (const Parameter& p : controls.parameters()) {
    SCOPED_TRACE(p.key + "=" + p.value());
    EXPECT_NO_THROW(controls.set(p.key, p.value()));
  }
  EXPECT_EQ(low, third);
  EXPECT_EQ(high, two_thirds);
  EXPECT_EQ(tiny, 1e-300);
  EXPECT_EQ(v, Vec3d(third, two_thirds, third));
  low = 0.5;
  EXPECT_NO_THROW(controls.reset_parameters());
  EXPECT_EQ(low, third);
  // Values nine digits do give back are still printed short, as people read them.
  double half = 0.1;
  Controls plain;
  plain.number("x", &half, 0, 1, "a short value");
  EXPECT_EQ(plain.parameters()[0].value(), "0.1");
}

}  // namespace
}  // namespace cglab
