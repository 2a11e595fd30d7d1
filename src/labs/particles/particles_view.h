// Lab 5's drawing half (Assignment 5): draws a ParticlesModel with legacy GL —
// motion-blurred line segments (or points, or view-aligned billboards) coloured by speed or age
// with a legend, additive blending, lit spherical obstacles, the emitter and the attractor, the
// curve's inputs and control points — through GL primitives or, for many particles, the CPU splat
// layer (splat/splat_layer.h) composited onto the frame; the teaching views' drawing (the
// inspected particle's trail, forces and bounce, the curve's construction); the
// panel's plots, legend, curve state and editor; and window mouse → model rays. It holds no
// state the model needs. Profiling goes to the context's profiler (core/profiler.h): with it
// enabled, draw() ends each section with glFinish so that GL work is charged to the section that
// issued it (`cglab bench particles`, rows lab-frame-*).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/math/mat.h"
#include "gl/gl.h"
#include "labs/lab_view.h"
#include "labs/particles/model/particles_model.h"
#include "splat/splat_layer.h"

namespace cglab {

class LapTimer;  // particles_view.cpp

class ParticlesView final : public LabView {
 public:
  explicit ParticlesView(ParticlesModel& model) : model_(model) {}

  void setup() override;
  void teardown() override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  // splat_fragments: the fragments the splat layer drew in the last frame (0 on the GL path).
  void inspect(JsonWriter& json) const override;

 private:
  // Drawing pieces, each in its own debug group.
  void draw_scene();
  void draw_obstacles();
  void draw_markers();
  void draw_curve_constraints();
  void draw_legend(int width, int height);
  void draw_particles(const Mat4d& view, LapTimer& timer);
  void splat_particles(const Mat4d& view, LapTimer& timer);
  void composite_layer();
  // Teaching views (particles_view_explain.cpp).
  void draw_inspected_particle();
  // With --student: the first particle whose step departs from cglab's, ringed (difference view),
  // and the panel's whose-functions notes and the departure in the grader's words.
  void draw_student_divergence();
  void panel_student();
  void draw_construction();
  void panel_teaching();
  void panel_inspector();
  void panel_construction();
  void panel_curve();
  bool ray_at(double x, double y, Ray* ray) const;

  ParticlesModel& model_;
  int viewport_w_ = 1280, viewport_h_ = 720;
  bool orbiting_ = false, dragging_obstacle_ = false;
  double last_x_ = 0, last_y_ = 0;

  // Per-frame buffers (client-side vertex arrays).
  std::vector<float> lines_;          // 6 per particle: tail, head
  std::vector<std::uint8_t> colors_;  // 8 per particle: RGBA at both ends
  std::vector<float> quads_;          // billboards: 4 corners × (xyz + uv)
  std::vector<std::uint8_t> quad_colors_;
  GLuint sprite_texture_ = 0;
  std::vector<Image> sprite_mips_;  // the sprite's mip chain, for the splat layer's billboards
  // The CPU splat renderer: its layer, the texture it is composited from, the tile quads.
  SplatLayer splat_;
  GLuint layer_texture_ = 0;
  int layer_w_ = 0, layer_h_ = 0;
  std::vector<float> tile_quads_;
  // Vertex buffers the arrays are streamed into (glBufferSubData into storage kept between frames,
  // so the driver neither reallocates nor page-faults fresh memory every frame).
  struct StreamBuffer {
    GLuint name = 0;
    std::size_t capacity = 0;
  };
  std::array<StreamBuffer, 3> buffers_{};  // positions, colors, billboard corners
  void stream(StreamBuffer& buffer, const void* data, std::size_t bytes);
};

}  // namespace cglab
