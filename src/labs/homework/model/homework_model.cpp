// See homework_model.h.
#include "labs/homework/model/homework_model.h"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <vector>

#include "core/math/orbit.h"
#include "homework/homework_questions.h"
#include "homework/homework_report.h"

namespace cglab {

namespace {

constexpr const char* kStepNames[HomeworkModel::kStepCount] = {"all", "triangle", "translated", "rotated"};

// Four digits for the status line; round-off residue (|x| < 1e-9 where the exact answer is 0,
// e.g. P0'' 's x) prints as 0, as the worked text does.
std::string point(const Vec3d& p) {
  const auto tidy = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : x + 0.0; };
  char text[96];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", tidy(p.x), tidy(p.y), tidy(p.z));
  return text;
}

}  // namespace

HomeworkModel::HomeworkModel(LabContext context)
    : LabModel(std::move(context)),
      solution_(homework::solve()),
      questions_(homework::questions()),
      answers_text_(homework::worked_answers(solution_)) {
  declare_controls();
}

void HomeworkModel::declare_controls() {
  controls_.choice("step", &step_, std::vector<std::string>(std::begin(kStepNames), std::end(kStepNames)),
                   "what the figure shows: all three steps side by side, the triangle and its normal (questions "
                   "1-4), after the translation T (5-6) or after the rotation R (7-9)");
  controls_.action("show.all", "0", "show the three steps side by side", [this] { show(Step::All); });
  controls_.action("show.triangle", "1", "show the triangle P0 P1 P2 and its normal n alone (questions 1-4)",
                   [this] { show(Step::Triangle); });
  controls_.action("show.translated", "2", "show the step T alone: P1 moved to the origin (questions 5-6)",
                   [this] { show(Step::Translated); });
  controls_.action("show.rotated", "3", "show the step R alone: the bottom edge turned onto +z (questions 7-9)",
                   [this] { show(Step::Rotated); });
  controls_.action("step.next", "Right", "the next step (all, triangle, after T, after R, all, ...)",
                   [this] { step_ = (step_ + 1) % kStepCount; });
  controls_.action("step.previous", "Left", "the step before",
                   [this] { step_ = (step_ + kStepCount - 1) % kStepCount; });
  controls_.boolean("normals", &normals_, "draw the normal n from each triangle's centroid (and its rejected twin -n)");
  controls_.action("normals.toggle", "n", "show or hide the normals", [this] { normals_ = !normals_; });
  controls_.boolean("axes", &axes_, "draw the world axes x, y, z and the reader's eye beyond +z");
  controls_.action("axes.toggle", "x", "show or hide the axes", [this] { axes_ = !axes_; });
  controls_.boolean("answers", &answers_,
                    "the panel shows the worked answers under the questions (off: questions only)");
  controls_.action("answers.toggle", "w", "show or hide the worked answers in the panel",
                   [this] { answers_ = !answers_; });
  controls_.number("camera.azimuth", &azimuth_deg_, -180, 180,
                   "the figure's view turned about y from the homework's view (degrees); drag to change");
  controls_.number("camera.elevation", &elevation_deg_, -89, 89,
                   "the figure's view tipped up or down from the homework's view (degrees); drag to change");
  controls_
      .number("camera.span", &span_, kMinSpan, kMaxSpan, "world units across a panel's shorter side; scroll to change")
      .with_log_scale();
  controls_.action("view.reset", "r", "back to the homework's own view of the figure", [this] {
    azimuth_deg_ = elevation_deg_ = 0;
    span_ = homework::kFigureSpan;
  });
  controls_.mouse("left-drag", "turn the figure's view (all panels alike)");
  controls_.mouse("wheel", "zoom the figure");
}

std::pair<int, int> HomeworkModel::step_questions() const {
  switch (step()) {
    case Step::Triangle:
      return {1, 4};
    case Step::Translated:
      return {5, 6};
    case Step::Rotated:
      return {7, 9};
    case Step::All:
      break;
  }
  return {1, static_cast<int>(homework::kQuestionCount)};
}

homework::FigureOptions HomeworkModel::figure_options() const {
  homework::FigureOptions options;
  options.step = step_ - 1;  // Step::All is −1, the three panels
  options.normals = normals_;
  options.axes = axes_;
  // Untouched, the view is the CLI figure's exactly (no round trip through angles).
  if (azimuth_deg_ != 0 || elevation_deg_ != 0)
    options.eye = orbit_eye(Vec3d(0, 0, 0), Vec3d(0, 1, 0), homework::kFigureEye, azimuth_deg_, elevation_deg_);
  options.span = span_;
  return options;
}

void HomeworkModel::orbit(double dx, double dy) { orbit_by_drag(azimuth_deg_, elevation_deg_, dx, dy); }

void HomeworkModel::zoom(double notches) { span_ = zoom_by_scroll(span_, notches, kMinSpan, kMaxSpan); }

std::string HomeworkModel::status() const {
  const homework::Solution& s = solution_;
  switch (step()) {
    case Step::Triangle:
      return "1 triangle P0 P1 P2, n = " + point(s.n) + " toward the reader";
    case Step::Translated:
      return "2 T translates by -P1 = " + point(-s.p[1]) + ": P1' = " + point(s.translated[1]);
    case Step::Rotated: {
      char angle[32];
      std::snprintf(angle, sizeof angle, "%.4g", degrees(s.angle));
      return std::string("3 R turns ") + angle + " deg about y: P0'' = " + point(s.rotated[0]) + " on +z";
    }
    case Step::All:
      break;
  }
  return "the triangle, after T, after R (keys 1 2 3 for one step alone)";
}

void HomeworkModel::inspect(JsonWriter& json) const {
  const homework::FigureOptions options = figure_options();
  json.key("step").value(kStepNames[step_]);
  json.key("normals").value(normals_).key("axes").value(axes_).key("answers").value(answers_);
  json.key("eye").value(options.eye).key("span").value(options.span);
  const homework::Points* shown[3] = {&solution_.p, &solution_.translated, &solution_.rotated};
  json.key("triangles").begin_array();
  for (int panel = 0; panel < 3; ++panel) {
    if (options.step >= 0 && panel != options.step) continue;
    json.begin_array();
    for (const Vec3d& v : *shown[panel]) json.value(v);
    json.end_array();
  }
  json.end_array();
  const auto [first, last] = step_questions();
  json.key("questions").begin_array();
  for (int k = first; k <= last; ++k) json.value(k);
  json.end_array();
}

}  // namespace cglab
