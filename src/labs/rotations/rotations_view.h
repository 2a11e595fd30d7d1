// The drawing half of Lab 2: RotationsModel's four helicopters drawn with legacy GL exactly as
// each scheme's call list says (glTranslatef / glRotatef / glMultMatrixf after glPushMatrix, under
// the view transform), the world and local axes, and the teaching panel (stored states, the GL
// calls, drift, gimbal lock, the right-click menu, the live matrix-stack tree).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/math/mat.h"
#include "labs/lab_view.h"
#include "labs/matrix_stack_trace.h"
#include "labs/model_drawing.h"
#include "labs/orbit_drag.h"
#include "labs/rotations/model/rotations_model.h"

namespace cglab {

class RotationsView final : public LabView {
 public:
  explicit RotationsView(RotationsModel& model);
  ~RotationsView() override;

  void setup() override;
  void teardown() override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  // `rotations dump` after the model's "inputs": "view" and, per helicopter, its scheme, the
  // modelview read back from GL and the model's stored state (docs/reference.md, "Rotations").
  void inspect(JsonWriter& json) const override;

  // What the last draw() read back from GL: the modelview before any helicopter's transform, and
  // each helicopter's modelview just before its geometry.
  struct Readback {
    Mat4d view = Mat4d::identity();
    std::array<Mat4d, rotations::HelicopterFleet::kCount> modelviews{};
  };
  const Readback& readback() const { return readback_; }
  // Every modelview operation of the last draw(), with GL's own modelview at each node.
  const MatrixStackTrace& trace() const { return trace_; }

 private:
  void input_menu_items();
  void label_helicopters() const;
  void helicopter_section(std::size_t i);
  void student_section() const;

  RotationsModel& model_;
  Readback readback_;
  MatrixStackTrace trace_;
  int selected_step_ = -1;                // the panel's selected node of the tree
  Mat4d projection_ = Mat4d::identity();  // as read back in the last draw(), for the panel's labels
  int view_width_ = 1, view_height_ = 1;  // of the last draw(): the view is the window's left part
  std::unique_ptr<helicopter::Model> helicopter_;
  std::unique_ptr<ModelHandle> model_handle_;
  std::vector<double> part_angles_;
  OrbitDrag drag_;
};

}  // namespace cglab
