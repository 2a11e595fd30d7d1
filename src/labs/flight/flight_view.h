// The drawing half of Lab 3: FlightModel's scene drawn with legacy GL — the scene-graph walk
// (glPushMatrix / glMultMatrixf / glPopMatrix), glFrustum, glLightfv, glMaterialfv, textures, the
// stencilled planar shadows — plus the teaching views (docs/teaching-views.md): the live matrix-stack
// tree, the follow camera's matrices in both readings, the shadow matrix and the stencil buffer
// shown as an image.
#pragma once

#include <string>
#include <vector>

#include "gl/mesh.h"
#include "labs/flight/model/flight_model.h"
#include "labs/lab_view.h"
#include "labs/matrix_stack_trace.h"
#include "labs/model_drawing.h"
#include "labs/orbit_drag.h"

namespace cglab {

class FlightView final : public LabView {
 public:
  explicit FlightView(FlightModel& model);
  void setup() override;
  void teardown() override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  // `flight dump` after the model's camera: the projection GL was given, the model's scene, and
  // every scene-graph node's modelview read back from GL in the main pass (docs/reference.md, "Flight").
  void inspect(JsonWriter& json) const override;

  // The modelview read back from GL (glGetFloatv) at each scene-graph node in the last main pass,
  // in drawing order.
  struct NodeRecord {
    std::string path;
    Mat4d modelview;
  };
  const std::vector<NodeRecord>& main_pass_nodes() const { return main_pass_nodes_; }
  // Every modelview operation of the last draw() (main and shadow pass), GL's modelview at each node.
  const MatrixStackTrace& trace() const { return trace_; }
  const Mat4d& projection() const { return projection_; }

  // The stencil view's color for a stencil value: 0 nothing drawn, 1 ground, 2 shadowed once,
  // 3 and more (never, with the stencil on) darkened again.
  static Vec3f stencil_color(unsigned value);

 private:
  void walk(const std::vector<flight::SceneNode>& nodes, std::size_t index);
  void draw_world_contents();
  void set_up_lighting();
  void draw_ground(bool mark_stencil);
  void draw_shadows();
  void draw_light_marker();
  void draw_stencil_view(int width, int height);
  void stack_window();
  void camera_window();
  void shadow_section();
  // With --student: whose matrices are drawn, the first departing one, and (difference view)
  // cglab's (T*C)^-1 and S beside the student's.
  void student_section();
  ModelDrawStyle helicopter_style(int k) const;

  FlightModel& model_;
  ModelHandle model_handle_;
  gl::MeshHandle ground_;
  GLuint fuselage_texture_ = 0, ground_texture_ = 0;
  std::vector<NodeRecord> main_pass_nodes_;
  Mat4d projection_ = Mat4d::identity();
  MatrixStackTrace trace_;
  TracedStack stack_{&trace_};
  int selected_step_ = -1;  // the panel's selected row of the matrix-stack tree
  OrbitDrag orbit_drag_;    // left drag turns the follow camera, the wheel zooms
};

}  // namespace cglab
