// The rotations lab with a student's functions (rotations_model.h, docs/exercises.md): the inputs
// so far replayed through the student's four apply functions in the child process
// (exercise/student_library.h), each state compared after every input with cglab's orientation
// of the same scheme, the student's GL matrix for drawing, and cglab's own scheme wherever the
// library has no such function, reports "not implemented" or fails (the lab goes on, saying so).
#include <algorithm>
#include <cmath>

#include "exercise/exercise_catalog.h"
#include "exercise/grader.h"
#include "exercise/rotations_exercise.h"
#include "exercise/wire.h"
#include "labs/rotations/model/rotations_model.h"

namespace cglab {

namespace {

constexpr double kBatchSeconds = 2.0;  // the whole replay of one change shares it

bool finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

void RotationsModel::sync_student() {
  if (!student_ || (student_history_ && *student_history_ == fleet_.history())) return;
  student_history_ = fleet_.history();
  const auto& inputs = *student_history_;
  student_notes_.clear();
  divergence_.reset();
  const long long deadline = exercise::monotonic_ms() + static_cast<long long>(kBatchSeconds * 1000);
  const auto& schemes = exercise::rotation_schemes();
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    const std::string& scheme = schemes[i];
    const char* apply = exercise::rotation_apply_function(scheme);
    const char* gl = exercise::rotation_gl_function(scheme);
    student_gl_[i].reset();
    std::string whose = "yours";
    // One call of the student's; on anything but an answer, the scheme is cglab's from then on.
    const auto call = [&](const char* function, std::vector<double> arguments) -> std::optional<std::vector<double>> {
      if (!student_broken_.empty()) return whose = student_broken_, std::nullopt;
      if (!student_->loads())
        return whose = "cglab's (your library cannot be used: " + student_->load_error() + ")", std::nullopt;
      exercise::CallOutcome outcome =
          student_->call(exercise::function_index(exercise::Lab::rotations, function), std::move(arguments), deadline);
      if (outcome.done() && finite(outcome.values)) return std::move(outcome.values);
      const std::string why = outcome.kind == exercise::CallOutcome::Kind::missing ? "not in your library"
                              : outcome.done()                                     ? "returned NaN"
                                                                                   : outcome.describe();
      whose = "cglab's (your " + std::string(function) + ": " + why + ")";
      if (outcome.kind == exercise::CallOutcome::Kind::crashed ||
          outcome.kind == exercise::CallOutcome::Kind::timed_out)
        student_broken_ = "cglab's (your code " + outcome.describe() + "; the lab stays on its own)";
      return std::nullopt;
    };
    const auto reference = exercise::make_orientation(scheme);
    std::vector<double> state = exercise::rotation_state(*reference);
    bool usable = true;
    for (std::size_t k = 0; k < inputs.size() && usable; ++k) {
      const auto answer = call(apply, exercise::rotation_apply_arguments(state, inputs[k]));
      reference->apply(inputs[k]);
      if (!answer) {
        usable = false;
        break;
      }
      state = *answer;
      const std::string mismatch =
          exercise::rotation_state_mismatch(scheme, state, exercise::rotation_state(*reference));
      if (!mismatch.empty() && (!divergence_ || divergence_->step > k + 1))
        divergence_ =
            Divergence{k + 1, scheme,
                       scheme + ": after input " + std::to_string(k + 1) + " (" + inputs[k].name() + "), " + mismatch};
    }
    if (usable) {
      if (const auto answer = call(gl, state)) {
        student_gl_[i] = exercise::gl_matrix_from_answer(scheme, *answer);
        const std::string mismatch = exercise::matrix_mismatch(
            *student_gl_[i], rotations::compose(reference->modeling_calls(Vec3d{})), exercise::kRotationTolerance);
        if (!mismatch.empty() && !divergence_)
          divergence_ = Divergence{inputs.size(), scheme,
                                   scheme + ": the states agree, but the matrix GL is given has " + mismatch};
      }
    }
    student_notes_.push_back(scheme + " (" + apply + ", " + gl + "): " + whose);
  }
}

std::vector<rotations::GlCall> RotationsModel::reference_calls_where_different(std::size_t i) const {
  if (!student_ || view() != View::difference || !student_gl_[i]) return {};
  const Mat4d reference = rotations::compose(fleet_.orientation(i).modeling_calls(Vec3d{}));
  if (exercise::matrix_mismatch(*student_gl_[i], reference, exercise::kRotationTolerance).empty()) return {};
  return fleet_.modeling_calls(i);
}

}  // namespace cglab
