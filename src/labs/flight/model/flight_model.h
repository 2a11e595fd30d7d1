// The GL-free half of Lab 3 (Assignment 3 Parts I and II): two hierarchical helicopters
// with moving subparts (flight::FlightScene), the follow camera, the switchable point light, the
// display switches (axes, textures, shadows, stencil, field of view) and the teaching views'
// switches — every control, the state, update, and the model's part of
// `cglab flight dump`. The view (flight_view.h) draws it with legacy GL.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exercise/student_library.h"
#include "flight/flight_scene.h"
#include "helicopter/helicopter_model.h"
#include "labs/lab_model.h"

namespace cglab {

class FlightModel final : public LabModel {
 public:
  explicit FlightModel(LabContext context);

  void update(double dt) override;
  bool animating() const override;
  std::string status() const override;
  // `flight dump` (docs/reference.md, "Flight") begins with the camera (follows, angles, distance, chase,
  // C and T); the view then adds the projection it set, inspect_scene(), and the node modelviews.
  void inspect(JsonWriter& json) const override;
  // The light, the helicopters' poses and subpart angles, and ground_y, as dump members.
  void inspect_scene(JsonWriter& json) const;

  const flight::FlightScene& scene() const { return scene_; }
  const helicopter::Model& helicopter_model() const { return model_; }
  int controlled() const { return controlled_; }
  // The follow camera under a mouse drag of (dx, dy) window pixels (0.4°/px) and wheel notches.
  void drag_camera(double dx, double dy);
  void zoom_camera(double notches);

  // Display switches (controls()).
  bool show_axes() const { return show_axes_; }
  bool show_part_axes() const { return show_part_axes_; }
  bool textures() const { return textures_; }
  bool shadows() const { return shadows_; }
  bool stencil() const { return stencil_; }
  double shadow_alpha() const { return shadow_alpha_; }
  double fovy_deg() const { return fovy_deg_; }
  // Teaching views.
  bool show_stack() const { return show_stack_; }
  bool show_camera() const { return show_camera_; }
  enum StencilView { kStencilOff = 0, kStencilCorner = 1, kStencilFull = 2 };
  int stencil_view() const { return stencil_view_; }

  // With a student's library (LabContext::student_library, docs/exercises.md): the view draws
  // with cglab's matrices (reference), the student's follow_camera C and T and shadow_matrix
  // (student), or the student's with cglab's camera and shadow beside (difference).
  enum class View { reference, student, difference };
  bool has_student() const { return student_ != nullptr; }
  View view() const { return static_cast<View>(view_); }
  // What the lab draws with: (T·C)⁻¹ and the ground-shadow matrix, the student's where the view
  // asks for them and the student's functions gave them, cglab's otherwise.
  Mat4d viewing_transform() const;
  Mat4d drawn_shadow_matrix() const;
  // Whose functions are drawn ("follow_camera: yours", "shadow_matrix: cglab's (…)").
  const std::vector<std::string>& student_notes() const { return student_notes_; }
  // The first departing matrix in the grader's words ("C: C = Rd Re Td (…): row 0, …").
  const std::optional<std::string>& student_divergence() const { return student_divergence_; }

 private:
  void declare_controls();
  // Calls the student's two functions for the current camera, pose and light.
  void sync_student();
  std::optional<std::vector<double>> call_student(int function, std::vector<double> arguments);

  helicopter::Model model_;
  flight::FlightScene scene_;
  int controlled_ = 0;           // which helicopter the keys fly
  bool show_axes_ = true;        // world and body axes
  bool show_part_axes_ = false;  // every subpart's axes as well
  bool textures_ = true;
  bool shadows_ = true;
  bool stencil_ = true;  // off: see the double darkening and spill the stencil prevents
  double shadow_alpha_ = 0.5;
  double fovy_deg_ = 55;
  bool show_stack_ = false;
  bool show_camera_ = false;
  int stencil_view_ = kStencilOff;

  std::unique_ptr<exercise::StudentLibrary> student_;
  int view_ = static_cast<int>(View::student);
  std::optional<Mat4d> student_view_, student_shadow_;
  std::vector<std::string> student_notes_;
  std::optional<std::string> student_divergence_;
  std::string student_broken_;  // non-empty once the student's code crashed or hung: why
};

}  // namespace cglab
