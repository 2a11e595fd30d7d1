// The rotations lab as the app sees it (model + view, no GL context needed for input): the view
// maps a mouse drag and the wheel onto the model's orbit camera.
#include <gtest/gtest.h>

#include "labs/rotations/model/rotations_model.h"
#include "labs/rotations/rotations_view.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

TEST(RotationsLab, DraggingOrbitsTheCameraAndScrollingZooms) {
  RotationsModel model(test_lab_context());
  RotationsView view(model);
  // The same drag given to a model alone: the view only forwards the pixels.
  RotationsModel alone(test_lab_context());
  alone.orbit(100, 40);
  const Mat4d before = model.view_matrix();
  MouseEvent e;
  e.type = MouseEvent::Type::Move;  // moving without a press does nothing
  e.x = 300;
  EXPECT_FALSE(view.mouse(e));
  e.type = MouseEvent::Type::Press;
  e.x = 100;
  e.y = 100;
  EXPECT_TRUE(view.mouse(e));
  e.type = MouseEvent::Type::Move;
  e.x = 200;
  e.y = 140;
  EXPECT_TRUE(view.mouse(e));
  e.type = MouseEvent::Type::Release;
  EXPECT_TRUE(view.mouse(e));
  EXPECT_NE(model.view_matrix(), before);
  EXPECT_EQ(model.view_matrix(), alone.view_matrix());
  e.type = MouseEvent::Type::Scroll;
  e.scroll = 2;
  EXPECT_TRUE(view.mouse(e));
  alone.zoom(2);
  EXPECT_EQ(model.view_matrix(), alone.view_matrix());
}

}  // namespace
}  // namespace cglab
