// Lab 4's drawing half: the model's image through glDrawPixels only (debug group
// `image`), fitted to the window; over it, in the same camera as GL lines, the top levels of the
// BVH (group `bvh`), the inspected pixel's ray tree (group `ray-tree`) and the ray the user cast
// (group `user-ray`); the
// panel's scene editor and illumination terms; window mouse → image pixels and orbit gestures.
#pragma once

#include "labs/lab_view.h"
#include "labs/raytrace/model/raytrace_model.h"

namespace cglab {

class RaytraceView final : public LabView {
 public:
  explicit RaytraceView(RaytraceModel& model) : model_(model) {}

  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;

 private:
  // Where the last draw put the image: lower-left window pixel and zoom (window pixels per pixel).
  struct Layout {
    int x0 = 0, y0 = 0;
    double zoom = 0;
  };
  // Sets GL's projection and modelview to the scene camera over the image's viewport (pushed).
  void begin_scene_camera() const;
  void end_scene_camera() const;
  void draw_bvh_overlay() const;
  void draw_ray_tree() const;
  // The segments in the scene camera, in draw_ray_tree's colours; `dashed`: the student's tree.
  void draw_segments(const std::vector<RaySegment>& segments, bool dashed) const;
  // A square around pixel (i, j) of the image, in window pixels (and a ring around it).
  void frame_pixel(int i, int j, float r, float g, float b, bool ring) const;
  // With --student (student and difference views): a ring at the first diverging pixel and both
  // its ray trees, cglab's solid and the student's dashed (group `student-divergence`).
  void draw_student_divergence() const;
  void panel_student() const;  // raytrace_inspector_panel.cpp
  void draw_user_ray() const;
  void pick(double x, double y);  // inspector: window pixel → image pixel → model
  void panel_scene_editor();      // raytrace_view_panel.cpp
  void panel_inspector() const;   // raytrace_inspector_panel.cpp
  void panel_user_ray() const;    // raytrace_view_panel.cpp

  RaytraceModel& model_;
  Layout layout_;
  bool dragging_ = false;
  double drag_x_ = 0, drag_y_ = 0;
};

}  // namespace cglab
