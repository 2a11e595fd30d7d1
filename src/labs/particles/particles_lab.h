// Lab 5's front-end (Assignment 5 Parts I and II): draws the particles library's system — motion-
// blurred line segments (or points, or view-aligned billboards) colored by speed or age with a
// legend, blending, lit spherical obstacles, the emitter and the attractor — and animates the
// emitter and the attractor along the closed Bézier curve of a value-set file (direct or forward
// differences, user-controlled t-increment), the curve's 7th column scaling the user's k1
// (particles/curve_animation.h), with the curve's inputs and control points drawable. Everything the user can change is declared once in controls_; panel() adds the live
// plots, the legend's numbers and the curve editor.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math/mat.h"
#include "curves/bezier_curve.h"
#include "curves/curve_walker.h"
#include "gl/gl.h"
#include "labs/lab.h"
#include "labs/particles/color_scale.h"
#include "labs/particles/splat_layer.h"
#include "particles/curve_animation.h"
#include "particles/particle_system.h"

namespace cglab {

class LapTimer;  // particles_lab.cpp

class ParticlesLab final : public Lab {
 public:
  ParticlesLab();
  ~ParticlesLab() override;

  void setup() override;
  void teardown() override;
  void update(double dt) override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  bool animating() const override { return !paused_; }
  std::string status() const override;

  // Where a frame's time goes (`cglab bench particles`, row lab-frame-*): with profiling on, draw()
  // ends each phase with glFinish so that GL work is charged to the phase that issued it.
  struct FrameProfile {
    double simulate_ms = 0;   // update(): the frame's steps, motion-blur starts, statistics
    double scene_ms = 0;      // clear, grid, obstacles, markers, curve (GL, finished)
    double fill_ms = 0;       // the particles' vertex and color arrays (CPU)
    double particles_ms = 0;  // upload and draw of the particles (GL, finished), splat included
    double splat_ms = 0;      // of which the CPU splat renderer's rasterisation (0 on the GL path)
    std::size_t fragments = 0;  // fragments the splat layer drew (passing the depth test)
    double legend_ms = 0;     // legend bar and numbers (GL, finished)
  };
  void set_profiling(bool on) { profiling_ = on; }
  const FrameProfile& profile() const { return profile_; }

  static constexpr int kMaxObstacles = 6;
  enum DrawMode { kLines = 0, kPoints = 1, kBillboards = 2 };
  enum ColorMode { kBySpeed = 0, kByAge = 1 };
  // Who draws the particles: GL primitives (the reference), the CPU splat layer (splat_layer.h),
  // or automatically the splat layer above kSplatAbove particles. The splat layer draws only the
  // additive blend; with blend off the particles always go through GL.
  enum Renderer { kAuto = 0, kGl = 1, kCpu = 2 };
  static constexpr std::size_t kSplatAbove = 16384;
  bool splatting() const;
  const particles::ParticleSystem& system() const { return *system_; }  // what is simulated (tests)

 private:
  void declare_controls();
  void reset();
  void simulate_frame();
  void sync_parameters();
  void load_curve(const std::string& path);
  void save_curve(const std::string& path) const;
  void rebuild_curve();
  void apply_curve_value();
  void record_statistics();

  // Drawing pieces, each in its own debug group.
  void draw_particles(const Mat4d& view, LapTimer& timer);
  void draw_obstacles();
  void draw_markers();
  void draw_curve_constraints();
  void draw_legend(int width, int height);
  void fill_colors();
  void splat_particles(const Mat4d& view, LapTimer& timer);
  void composite_layer();

  Mat4d view_matrix() const;
  Mat4d projection_matrix(int width, int height) const;
  bool pick_obstacle(double x, double y);
  bool ray_through(double x, double y, Vec3d* origin, Vec3d* direction) const;

  std::unique_ptr<particles::ParticleSystem> system_;
  std::uint64_t seed_ = 1;
  int count_ = 20000;
  int steps_per_frame_ = 1;
  int threads_ = 0;
  int warmup_steps_ = 300;
  bool needs_warmup_ = true;
  bool paused_ = false;
  bool single_step_ = false;

  // Obstacles as the panel edits them: the first obstacle_count_ are simulated.
  int obstacle_count_ = 4;
  std::array<particles::Obstacle, kMaxObstacles> obstacles_{};

  // Drawing.
  int draw_mode_ = kLines;
  int color_mode_ = kBySpeed;
  bool blending_ = true;
  double point_size_ = 2.0;
  double billboard_size_ = 0.04;
  double speed_scale_ = 8.0;  // speed at the top of the legend
  bool show_obstacles_ = true;
  int renderer_ = kAuto;

  // Camera (orbit about the scene centre).
  double azimuth_deg_ = 20, elevation_deg_ = 18, distance_ = 11;
  bool orbiting_ = false, dragging_obstacle_ = false;
  int dragged_ = -1;
  double last_x_ = 0, last_y_ = 0;
  Vec3d drag_offset_;
  int viewport_w_ = 1280, viewport_h_ = 720;

  // Bézier animation: columns 0-2 the emitter, 3-5 the attractor, 6 a factor on the user's k1_
  // (particles/curve_animation.h; as many columns as the file has).
  double k1_ = particles::ParticleParameters{}.k1;  // the user's k1 (the control); simulated: scaled
  double k1_reference_ = 1;                          // mean |column 6| of the curve's input sets
  std::string curve_path_;
  std::unique_ptr<curves::BezierCurve> curve_;
  std::unique_ptr<curves::CurveWalker> walker_;
  bool animate_curve_ = true;
  bool show_curve_ = false;
  double t_increment_ = particles::kDefaultCurveIncrement;
  int curve_method_ = 1;  // 0 direct, 1 forward differences
  double forward_error_ = 0;  // |forward − direct| at the current sample, shown in the panel
  std::string curve_message_;

  // Per-frame buffers (client-side vertex arrays).
  std::vector<float> previous_;   // 3 per particle: position before this frame's steps
  std::vector<float> lines_;      // 6 per particle: previous, current
  std::vector<unsigned char> colors_;  // 8 per particle: RGBA at both ends
  std::vector<Rgba> color_table_;      // the colour scale of color_table_mode_, sampled
  int color_table_mode_ = -1;
  std::vector<float> quads_;      // billboards: 4 corners × (xyz + uv)
  std::vector<unsigned char> quad_colors_;
  GLuint sprite_texture_ = 0;
  std::vector<Image> sprite_mips_;  // the sprite's mip chain, for the splat layer's billboards
  // The CPU splat renderer: its layer, the texture it is composited from, the tile quads.
  SplatLayer splat_;
  std::unique_ptr<ThreadPool> draw_pool_;  // colours and splat bands, `threads` workers
  ThreadPool& draw_pool();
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

  // Live plots.
  static constexpr int kHistory = 240;
  std::array<float, kHistory> count_history_{}, speed_history_{}, energy_history_{};
  int history_next_ = 0, history_size_ = 0;
  double step_ms_ = 0;
  bool profiling_ = false;
  FrameProfile profile_;
};

std::unique_ptr<Lab> make_particles_lab(const LabContext& context);

}  // namespace cglab
