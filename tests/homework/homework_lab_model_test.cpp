// The homework lab's model without GL: its controls and keys, the steps and the
// questions each step answers, the switches reaching the figure's options, the orbit turning the
// figure's view by the orbit camera's 0.4° per pixel (checked with GLM's rotation), and the texts
// and dump holding the hand-derived answers (homework_expected.h).
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "homework_expected.h"
#include "labs/homework/homework_view.h"
#include "labs/homework/model/homework_model.h"
#include "support/json_reader.h"
#include "support/test_lab_context.h"

namespace cglab {
namespace {

using Step = HomeworkModel::Step;

TEST(HomeworkLabModel, DeclaresItsActionsWithKeysAndHelp) {
  HomeworkModel model(test_lab_context());
  const std::pair<const char*, const char*> expected[] = {
      {"show.all", "0"},       {"show.triangle", "1"},    {"show.translated", "2"}, {"show.rotated", "3"},
      {"step.next", "Right"},  {"step.previous", "Left"}, {"normals.toggle", "n"},  {"axes.toggle", "x"},
      {"answers.toggle", "w"}, {"view.reset", "r"}};
  for (const auto& [name, key] : expected) {
    const Action* a = model.controls().find_action(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->key, key) << name;
    EXPECT_FALSE(a->help.empty()) << name;
  }
  EXPECT_FALSE(model.controls().mouse_bindings().empty());
  EXPECT_THROW(model.controls().invoke("show.everything"), Error);
  EXPECT_THROW(model.controls().set("step=sideways"), Error);
}

TEST(HomeworkLabModel, StepsCycleAndNameTheQuestionsTheyAnswer) {
  HomeworkModel model(test_lab_context());
  EXPECT_EQ(model.step(), Step::All);
  EXPECT_EQ(model.step_questions(), (std::pair{1, 9}));
  EXPECT_EQ(model.figure_options().step, -1) << "all three panels, as the CLI's figure";
  model.controls().invoke("show.translated");
  EXPECT_EQ(model.step(), Step::Translated);
  EXPECT_EQ(model.step_questions(), (std::pair{5, 6}));
  EXPECT_EQ(model.figure_options().step, 1);
  model.controls().invoke_all("step.next");
  EXPECT_EQ(model.step(), Step::Rotated);
  EXPECT_EQ(model.step_questions(), (std::pair{7, 9}));
  model.controls().invoke("step.next");
  EXPECT_EQ(model.step(), Step::All) << "wraps";
  model.controls().invoke("step.previous");
  EXPECT_EQ(model.step(), Step::Rotated);
  model.controls().set("step=triangle");
  EXPECT_EQ(model.step_questions(), (std::pair{1, 4}));
  EXPECT_EQ(model.figure_options().step, 0);
}

TEST(HomeworkLabModel, SwitchesReachTheFigure) {
  HomeworkModel model(test_lab_context());
  EXPECT_TRUE(model.figure_options().normals);
  EXPECT_TRUE(model.figure_options().axes);
  EXPECT_TRUE(model.answers());
  model.controls().invoke_all("normals.toggle axes.toggle answers.toggle");
  EXPECT_FALSE(model.figure_options().normals);
  EXPECT_FALSE(model.figure_options().axes);
  EXPECT_FALSE(model.answers());
  model.controls().set("axes=true");
  EXPECT_TRUE(model.figure_options().axes);
}

TEST(HomeworkLabModel, DragTurnsTheFiguresViewAndResetRestoresIt) {
  HomeworkModel model(test_lab_context());
  EXPECT_EQ(model.figure_options().eye, homework::kFigureEye) << "untouched: exactly the CLI's view";
  EXPECT_EQ(model.figure_options().span, homework::kFigureSpan);
  model.orbit(-50, 0);  // dragging left swings the camera right: +20° about y
  const Vec3d eye = model.figure_options().eye;
  const glm::dvec4 want = glm::rotate(glm::dmat4(1), glm::radians(20.0), glm::dvec3(0, 1, 0)) *
                          glm::dvec4(homework::kFigureEye.x, homework::kFigureEye.y, homework::kFigureEye.z, 0);
  EXPECT_NEAR(eye.x, want.x, 1e-9);
  EXPECT_NEAR(eye.y, want.y, 1e-9);
  EXPECT_NEAR(eye.z, want.z, 1e-9);
  model.zoom(2);
  EXPECT_NEAR(model.figure_options().span, homework::kFigureSpan * 0.81, 1e-9);
  model.zoom(-100);
  EXPECT_EQ(model.figure_options().span, HomeworkModel::kMaxSpan);
  model.controls().invoke("view.reset");
  EXPECT_EQ(model.figure_options().eye, homework::kFigureEye);
  EXPECT_EQ(model.figure_options().span, homework::kFigureSpan);
}

TEST(HomeworkLabModel, QuestionsAndAnswersAreTheHomeworksInOrder) {
  HomeworkModel model(test_lab_context());
  for (std::size_t k = 0; k < homework::kQuestionCount; ++k) {
    const std::string number = std::to_string(k + 1) + ") ";
    EXPECT_EQ(model.questions()[k].rfind(number, 0), 0u) << model.questions()[k];
    EXPECT_EQ(model.worked_answers()[k].rfind(number, 0), 0u) << model.worked_answers()[k];
  }
  EXPECT_NE(model.questions()[6].find("e) a quaternion"), std::string::npos);
  // Hand-derived: T translates by −P1 = (−20, −3, 3); P0' = (−12, 0, 6); n = (54, 0, 108).
  EXPECT_NE(model.worked_answers()[4].find("(-20, -3, 3)"), std::string::npos) << model.worked_answers()[4];
  EXPECT_NE(model.worked_answers()[5].find("P0' = (-12, 0, 6)"), std::string::npos) << model.worked_answers()[5];
  EXPECT_NE(model.worked_answers()[1].find("(54, 0, 108)"), std::string::npos) << model.worked_answers()[1];
  model.controls().invoke("show.translated");
  EXPECT_NE(model.status().find("(-20, -3, 3)"), std::string::npos) << model.status();
  model.controls().invoke("show.rotated");  // P0'' = (0, 0, 6√5 ≈ 13.42), its x round-off shown as 0
  EXPECT_NE(model.status().find("(0, 0, 13.42)"), std::string::npos) << model.status();
}

TEST(HomeworkLabModel, TheDumpHoldsTheShownTriangle) {
  HomeworkModel model(test_lab_context());
  model.controls().invoke_all("show.rotated normals.toggle");
  const testing::Json dump = testing::JsonParser::parse(inspected_json(model));
  EXPECT_EQ(dump["step"].string, "rotated");
  EXPECT_FALSE(dump["normals"].boolean);
  ASSERT_EQ(dump["triangles"].array.size(), 1u);
  const homework::test::Expected e;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(dump["triangles"][0][i][c].number, e.rotated[i][c], 1e-12) << i << " " << c;
  ASSERT_EQ(dump["questions"].array.size(), 3u);
  EXPECT_EQ(dump["questions"][0].number, 7);
  model.controls().invoke("show.all");
  JsonWriter all;
  all.begin_object();
  model.inspect(all);
  all.end_object();
  EXPECT_EQ(testing::JsonParser::parse(all.str())["triangles"].array.size(), 3u);
}

// The view's mouse (labs/orbit_drag.h) reaches the model: a left drag of 50 pixels to the left
// turns the view 20° about y, the wheel zooms, the right button is not the view's. No GL is needed
// for input.
TEST(HomeworkLabView, LeftDragOrbitsAndTheWheelZooms) {
  HomeworkModel model(test_lab_context());
  HomeworkView view(model);
  auto event = [](MouseEvent::Type type, double x, double y, int button = 0) {
    MouseEvent e;
    e.type = type, e.x = x, e.y = y, e.button = button;
    return e;
  };
  EXPECT_FALSE(view.mouse(event(MouseEvent::Type::Press, 100, 100, 1)));
  EXPECT_FALSE(view.mouse(event(MouseEvent::Type::Move, 50, 100))) << "no drag without a left press";
  EXPECT_TRUE(view.mouse(event(MouseEvent::Type::Press, 100, 100)));
  EXPECT_TRUE(view.mouse(event(MouseEvent::Type::Move, 70, 100)));
  EXPECT_TRUE(view.mouse(event(MouseEvent::Type::Move, 50, 100)));
  EXPECT_TRUE(view.mouse(event(MouseEvent::Type::Release, 50, 100)));
  EXPECT_NEAR(model.controls().find_parameter("camera.azimuth")->number[0], 20, 1e-12);
  MouseEvent wheel = event(MouseEvent::Type::Scroll, 0, 0);
  wheel.scroll = 1;
  EXPECT_TRUE(view.mouse(wheel));
  EXPECT_NEAR(model.figure_options().span, homework::kFigureSpan * 0.9, 1e-9);
}

}  // namespace
}  // namespace cglab
