// The GL-free half of the homework lab ("a view in the launcher"): the written
// homework (src/homework/) solved once, which of its steps the figure shows — the triangle and its
// normal (questions 1–4), after the translation T (5–6), after the rotation R (7–9), or all three
// side by side — what the figure draws (normals, axes), the figure's orbit view, and whether the
// panel shows the worked answers or only the questions. Every number comes from homework::solve()
// and every text from the library's own wording (homework_questions.h, homework_report.h).
#pragma once

#include <array>
#include <string>

#include "homework/homework.h"
#include "homework/homework_figure.h"
#include "labs/lab_model.h"
#include "raster/frame_buffer.h"

namespace cglab {

class HomeworkModel final : public LabModel {
 public:
  // The steps, in the order of the `step` choice: Step::All is the CLI's figure.
  enum class Step { All, Triangle, Translated, Rotated };
  static constexpr int kStepCount = 4;

  explicit HomeworkModel(LabContext context);

  std::string status() const override;
  // The dump: the step, the switches, the view and the triangle(s) the figure shows.
  void inspect(JsonWriter& json) const override;

  Step step() const { return static_cast<Step>(step_); }
  bool normals() const { return normals_; }
  bool axes() const { return axes_; }
  bool answers() const { return answers_; }
  // The questions (1-based, inclusive) the shown step answers: all nine for Step::All.
  std::pair<int, int> step_questions() const;

  const homework::Solution& solution() const { return solution_; }
  // Question k at index k−1, as the homework words it, and its worked answer (the library's text).
  const std::array<std::string, homework::kQuestionCount>& questions() const { return questions_; }
  const std::array<std::string, homework::kQuestionCount>& worked_answers() const { return answers_text_; }

  // What the figure draws now; the view draws figure(width, height) of it.
  homework::FigureOptions figure_options() const;
  raster::FrameBuffer figure(int width, int height) const {
    return homework::render_figure(solution_, width, height, figure_options());
  }

  // The figure's view: a drag by (dx, dy) window pixels turns it (core/math/orbit.h); wheel notches
  // zoom (positive: closer).
  void orbit(double dx, double dy);
  void zoom(double notches);

  static constexpr double kMinSpan = 6, kMaxSpan = 150;

 private:
  void declare_controls();
  void show(Step step) { step_ = static_cast<int>(step); }

  homework::Solution solution_;
  std::array<std::string, homework::kQuestionCount> questions_, answers_text_;
  int step_ = static_cast<int>(Step::All);
  bool normals_ = true, axes_ = true, answers_ = true;
  double azimuth_deg_ = 0, elevation_deg_ = 0;  // turned from the CLI figure's view (0, 0: that view)
  double span_ = homework::kFigureSpan;
};

}  // namespace cglab
