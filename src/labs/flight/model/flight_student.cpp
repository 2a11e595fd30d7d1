// The flight lab with a student's follow_camera and shadow_matrix (flight_model.h,
// docs/exercises.md): both called in the child process (exercise/student_library.h) whenever the
// every frame for the current camera, followed pose and light, checked as the grader checks them
// (exercise/flight_exercise.h), and drawn with in the student and difference views. A function
// the library lacks, refuses or gets wrong with NaN is cglab's; a crash or a hang leaves the lab
// on cglab's matrices for the rest of the session, and the notes say so.
#include <algorithm>
#include <cmath>

#include "exercise/flight_exercise.h"
#include "exercise/grader.h"
#include "exercise/wire.h"
#include "flight/light_and_ground.h"
#include "labs/flight/model/flight_model.h"

namespace cglab {

namespace {

constexpr int kFollowCamera = 0, kShadowMatrix = 1;  // exercise_functions(flight) order
constexpr const char* kNames[] = {"follow_camera", "shadow_matrix"};
constexpr long long kCallMilliseconds = 2000;

}  // namespace

std::optional<std::vector<double>> FlightModel::call_student(int function, std::vector<double> arguments) {
  const std::string name = kNames[function];
  if (!student_broken_.empty()) {
    student_notes_.push_back(name + ": " + student_broken_);
    return std::nullopt;
  }
  if (!student_->loads()) {
    student_notes_.push_back(name + ": cglab's (your library cannot be used: " + student_->load_error() + ")");
    return std::nullopt;
  }
  exercise::CallOutcome outcome =
      student_->call(function, std::move(arguments), exercise::monotonic_ms() + kCallMilliseconds);
  const bool finite =
      std::all_of(outcome.values.begin(), outcome.values.end(), [](double v) { return std::isfinite(v); });
  if (outcome.done() && finite) return outcome.values;
  using Kind = exercise::CallOutcome::Kind;
  if (outcome.kind == Kind::crashed || outcome.kind == Kind::timed_out) {
    student_broken_ = "cglab's (yours " + outcome.describe() + "; the lab stays on its own)";
    student_notes_.push_back(name + ": " + student_broken_);
  } else {
    student_notes_.push_back(name + ": cglab's (" +
                             (outcome.kind == Kind::missing ? std::string("not in your library")
                              : outcome.done()              ? std::string("yours returned NaN")
                                                            : "yours: " + outcome.describe()) +
                             ")");
  }
  return std::nullopt;
}

void FlightModel::sync_student() {
  if (!student_) return;
  student_notes_.clear();
  student_divergence_.reset();
  student_view_.reset();
  student_shadow_.reset();
  const auto& camera = scene_.camera;
  const Mat4d pose = scene_.followed().pose;
  if (const auto out = call_student(kFollowCamera, exercise::follow_camera_arguments(camera, pose))) {
    student_notes_.push_back("follow_camera: yours");
    const Mat4d C = exercise::get_matrix(*out, 0), T = exercise::get_matrix(*out, 16);
    bool ok = false;
    const Mat4d view = inverse(T * C, &ok);
    if (ok) student_view_ = view;
    if (auto departure = exercise::follow_camera_departure(camera, pose, *out, ", the followed helicopter's pose"))
      student_divergence_ = departure->matrix + ": " + departure->message;
  }
  const Vec3d light = scene_.light.position;
  if (const auto out = call_student(kShadowMatrix, {light.x, light.y, light.z, scene_.ground.y})) {
    student_notes_.push_back("shadow_matrix: yours");
    student_shadow_ = exercise::get_matrix(*out, 0);
    if (!student_divergence_)
      if (auto departure = exercise::shadow_departure(light, scene_.ground.y, *student_shadow_))
        student_divergence_ = "S: " + *departure;
  }
}

Mat4d FlightModel::viewing_transform() const {
  if (student_view_ && view() != View::reference) return *student_view_;
  return scene_.view();
}

Mat4d FlightModel::drawn_shadow_matrix() const {
  if (student_shadow_ && view() != View::reference) return *student_shadow_;
  return flight::shadow_matrix(scene_.light, scene_.ground);
}

}  // namespace cglab
