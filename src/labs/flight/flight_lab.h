// Lab 3 (Assignment 3): two hierarchical helicopters with moving subparts, a follow camera with
// glFrustum perspective, a world-fixed point light with switchable ambient/diffuse/specular,
// two textures under GL_MODULATE, and planar projected shadows on a stenciled ground quad.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flight/flight_scene.h"
#include "gl/mesh.h"
#include "labs/lab.h"
#include "labs/model_drawing.h"

namespace cglab {

class FlightLab : public Lab {
 public:
  FlightLab();
  void setup() override;
  void teardown() override;
  void update(double dt) override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  bool animating() const override;
  std::string status() const override;

  // The modelview read back from GL (glGetFloatv) at each scene-graph node in the last main pass,
  // in drawing order — `cglab flight dump` prints these (CONTRACTS.md, Flight).
  struct NodeRecord {
    std::string path;
    Mat4d modelview;
  };
  const std::vector<NodeRecord>& main_pass_nodes() const { return main_pass_nodes_; }
  const flight::FlightScene& scene() const { return scene_; }

 private:
  void declare_controls();
  void walk(const std::vector<flight::SceneNode>& nodes, std::size_t index);
  void draw_world_contents();
  void set_up_lighting();
  void draw_ground(bool mark_stencil);
  void draw_shadows();
  void draw_light_marker();
  ModelDrawStyle helicopter_style(int k) const;

  helicopter::Model model_;
  flight::FlightScene scene_;
  int controlled_ = 0;          // which helicopter the keys fly
  bool show_axes_ = true;       // world and body axes
  bool show_part_axes_ = false; // every subpart's axes as well
  bool textures_ = true;
  bool shadows_ = true;
  bool stencil_ = true;         // off: see the double darkening and spill the stencil prevents
  double shadow_alpha_ = 0.5;
  double fovy_deg_ = 55;

  ModelHandle model_handle_;
  gl::MeshHandle ground_;
  GLuint fuselage_texture_ = 0, ground_texture_ = 0;
  std::vector<NodeRecord> main_pass_nodes_;
  bool dragging_ = false;
  double drag_x_ = 0, drag_y_ = 0;
};

std::unique_ptr<Lab> make_flight_lab(const LabContext& context);

}  // namespace cglab
