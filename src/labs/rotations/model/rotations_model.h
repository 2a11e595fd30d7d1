// The GL-free half of Lab 2 (Assignment 2): four helicopters turned by the same ±X/±Y/±Z
// inputs through four rotation representations (rotations/helicopter_fleet.h), the orbit camera
// that looks at them, the teaching actions (gimbal-lock demo, random inputs, repair) and the
// optional animation of each 15° turn — display only: the stored state changes
// by the spec's exact steps at once, and the view draws display_calls(), which ease from the state
// before the turn to the state after it by the scheme's own rule.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/math/mat.h"
#include "exercise/student_library.h"
#include "labs/lab_model.h"
#include "rotations/helicopter_fleet.h"

namespace cglab {

class RotationsModel final : public LabModel {
 public:
  explicit RotationsModel(LabContext context);

  void update(double dt) override;
  bool animating() const override { return turn_animation_.has_value(); }
  std::string status() const override;
  // Headless pictures show the stored state: the turn animation is off for them.
  void set_offline(bool offline) override;
  // `rotations dump` (docs/reference.md): the inputs since the last reset. The view adds the GL
  // read-backs and, through stored_state(), each helicopter's stored state beside its modelview.
  void inspect(JsonWriter& json) const override;
  // Helicopter i's stored state as dump members: its angles / matrix / quaternion, position, drift.
  void stored_state(JsonWriter& json, std::size_t i) const;

  const rotations::HelicopterFleet& fleet() const { return fleet_; }
  // The camera transform multiplied onto the identity modelview: look_at of the orbit about the
  // rectangle's centre.
  Mat4d view_matrix() const;
  // The modeling calls to draw helicopter i with now: the fleet's exact calls, or, while a turn is
  // animated, that scheme's calls for the turn done by the eased fraction so far.
  std::vector<rotations::GlCall> display_calls(std::size_t i) const;
  // 0…1 through the animated turn (1 when none is animated).
  double turn_fraction() const;

  // The orbit camera (core/math/orbit.h): a drag by (dx, dy) window pixels; wheel notches.
  void orbit(double dx, double dy);
  void zoom(double notches);

  // With a student's library (LabContext::student_library, docs/exercises.md): every input also
  // goes through the student's four apply functions, and the view draws each helicopter with the
  // matrix the student's GL function gives (student), or that and, where it departs, the
  // reference's local axes beside it (difference). The first input whose state departs is kept.
  enum class View { reference, student, difference };
  bool has_student() const { return student_ != nullptr; }
  View view() const { return static_cast<View>(view_); }
  const std::vector<std::string>& student_notes() const { return student_notes_; }
  struct Divergence {
    std::size_t step = 0;  // 1-based input; history().size() for the GL matrix after all of them
    std::string scheme;
    std::string message;
  };
  const std::optional<Divergence>& divergence() const { return divergence_; }
  // The difference view: the reference's modeling calls for helicopter i where the student's
  // matrix departs from them (the view draws its axes there too); else none.
  std::vector<rotations::GlCall> reference_calls_where_different(std::size_t i) const;

  bool local_axes() const { return local_axes_; }
  bool show_stack() const { return show_stack_; }
  static constexpr double kTurnSeconds = 0.3;  // one animated 15° turn

 private:
  void declare_controls();
  void turn(const rotations::RotationInput& input);
  void demonstrate_gimbal_lock();
  void apply_random_inputs(int count);
  // Runs the inputs so far through the student's functions when they changed (model/rotations_student.cpp).
  void sync_student();

  // The stored states before the last input, kept only while its turn is animated.
  struct TurnAnimation {
    rotations::RotationInput input;
    rotations::EulerOrientation euler;
    Mat4d local, world;
    Quatd quaternion;
    double seconds = 0;
  };

  rotations::HelicopterFleet fleet_;
  std::unique_ptr<exercise::StudentLibrary> student_;
  int view_ = int(View::student);
  std::vector<std::string> student_notes_;
  std::optional<Divergence> divergence_;
  std::optional<std::vector<rotations::RotationInput>> student_history_;  // what the student states are for
  std::array<std::optional<Mat4d>, 4> student_gl_;  // per helicopter: the student's modeling matrix
  std::string student_broken_;                      // once the student's code crashed or hung: why
  std::optional<TurnAnimation> turn_animation_;
  double azimuth_deg_ = 35, elevation_deg_ = 22, distance_ = 19.5;
  bool reorthonormalize_ = false;
  bool local_axes_ = true;
  bool animate_turns_ = false;
  bool offline_ = false;
  bool show_stack_ = false;
  unsigned random_batches_ = 0;  // seeds successive random-input batches differently
};

}  // namespace cglab
