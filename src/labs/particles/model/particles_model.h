// Lab 5's GL-free half (Assignment 5 Parts I and II): the particle system
// (particles::ParticleSystem) with the lab's controls, the closed Bézier curve that animates the
// emitter, the attractor and k1 (particles/curve_animation.h — what `cglab particles run --curve`
// replays), the camera, obstacle picking and dragging in model coordinates, the particles'
// colours, the live statistics, and the teaching views' numbers (the particle inspector and
// the curve's construction). ParticlesView (../particles_view.h) draws it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "curves/bezier_curve.h"
#include "curves/curve_walker.h"
#include "labs/lab_model.h"
#include "labs/particles/model/particle_colors.h"
#include "labs/particles/model/particle_inspector.h"
#include "labs/particles/model/particles_camera.h"
#include "labs/particles/model/particles_student.h"
#include "particles/curve_animation.h"
#include "particles/particle_system.h"

namespace cglab {

class ParticlesModel final : public LabModel {
 public:
  explicit ParticlesModel(LabContext context);
  ~ParticlesModel() override;

  void update(double dt) override;
  bool animating() const override { return !paused_; }
  std::string status() const override;
  void inspect(JsonWriter& json) const override;

  static constexpr int kMaxObstacles = 6;
  static constexpr double kObstacleRange = 6;  // every obstacle centre coordinate lies in ±this
  enum DrawMode { kLines = 0, kPoints = 1, kBillboards = 2 };
  // Who draws the particles: GL primitives (the reference), the CPU splat layer (splat/), or
  // automatically the splat layer above kSplatAbove particles. The splat layer draws only the
  // additive blend; with blend off the particles always go through GL.
  enum Renderer { kAuto = 0, kGl = 1, kCpu = 2 };
  static constexpr std::size_t kSplatAbove = 16384;

  // How the view draws the particles (the controls').
  struct Appearance {
    int draw_mode = kLines;
    int color_by = static_cast<int>(ColorBy::Speed);
    bool blending = true;
    double point_size = 2.0;
    double billboard_size = 0.04;
    double speed_scale = 8.0;  // speed at the top of the legend
    bool show_obstacles = true;
    int renderer = kAuto;
  };
  const Appearance& appearance() const { return appearance_; }
  bool splatting() const;

  // What drawing the last frame took, as the view reports it: the dump's splat_fragments and the
  // figures `cglab bench particles` prints, read here instead of from the dump's text.
  struct DrawStatistics {
    bool cpu_splat = false;           // drawn by the CPU splat layer (else by GL primitives)
    std::size_t splat_fragments = 0;  // fragments the splat layer drew (0 on the GL path)
  };
  const DrawStatistics& draw_statistics() const { return draw_statistics_; }
  void report_drawn(const DrawStatistics& statistics) { draw_statistics_ = statistics; }

  const particles::ParticleSystem& system() const { return *system_; }
  // Motion-blur tails: 3 floats per particle, its position before this frame's steps (a re-emitted
  // particle's at the emitter).
  const std::vector<float>& tails() const { return tails_; }
  // RGBA bytes per particle (particle_colors.h) on the simulation's threads.
  void fill_colors(std::vector<std::uint8_t>& out);
  // The simulation's worker threads (the context's pool), lent to the view's per-particle work
  // between steps; null when the context lent none.
  ThreadPool* pool() { return system_->pool(); }

  // Camera and picking. The view turns window points into rays (ParticlesCamera::ray_through).
  ParticlesCamera& camera() { return camera_; }
  const ParticlesCamera& camera() const { return camera_; }
  int obstacle_count() const { return obstacle_count_; }
  const particles::Obstacle& obstacle(int i) const { return obstacles_[static_cast<std::size_t>(i)]; }
  // The nearest obstacle the ray hits becomes the dragged one; false if none.
  bool begin_obstacle_drag(const Ray& ray);
  // Moves the dragged obstacle in the plane through its centre facing the camera, under the ray.
  void drag_obstacle(const Ray& ray);
  void end_obstacle_drag() { dragged_ = -1; }
  int dragged_obstacle() const { return dragged_; }

  // The particle inspector.
  void pick_particle(const Ray& ray, double max_angle);
  const ParticleInspector& inspector() const { return inspector_; }
  std::optional<particles::StepExplanation> explanation() const {
    return inspector_.explain(system_->parameters(), system_->state());
  }

  // The lab's simulation parameters as a particle config (docs/reference.md, "Particles",
  // particles/particle_config.h — what `cglab particles run --config` reads): the user's k1 (not
  // the curve's scaling of it), count and the obstacles in use. Open config… reads one over them,
  // all or nothing: a bad line, a value outside the lab's range (its slider's, --set's) or more
  // than kMaxObstacles obstacles throws InputError(FILE, LINE) and changes nothing; read, the
  // particles are emitted again. Save config as… writes them (atomically).
  particles::ParticleParameters config_parameters() const;
  void load_config(const std::string& path);
  void save_config(const std::string& path) const;

  // The Bézier animation (columns 0-2 the emitter, 3-5 the attractor, 6 a factor on k1).
  const curves::BezierCurve* curve() const { return curve_.get(); }
  const curves::CurveWalker* walker() const { return walker_.get(); }
  bool show_curve() const { return show_curve_; }
  bool show_construction() const { return show_construction_; }
  bool animate_curve() const { return animate_curve_; }
  bool forward_method() const { return curve_method_ == 1; }
  double forward_error() const { return forward_error_; }
  double user_k1() const { return k1_; }
  double k1_reference() const { return k1_reference_; }
  const std::string& curve_path() const { return curve_path_; }
  const std::string& curve_message() const { return curve_message_; }
  void set_curve_message(std::string message) { curve_message_ = std::move(message); }
  void load_curve(const std::string& path);
  void save_curve(const std::string& path) const;
  // The curve editor's new input sets; the walker keeps its place.
  void set_curve_points(curves::ValueSets points);

  // Live plots: ring buffers of kHistory samples, next_ the slot written next.
  static constexpr int kHistory = 240;
  struct History {
    std::array<float, kHistory> count{}, speed{}, energy{};
    int next = 0, size = 0;
  };
  const History& history() const { return history_; }
  double step_ms() const { return step_ms_; }

  // With a student's library (LabContext::student_library, docs/exercises.md): the view shows the
  // reference (cglab's step), the student's (the simulation goes on from the student's euler_step
  // and bounce), or the difference (the student's, with the first departing particle marked).
  enum class View { reference, student, difference };
  bool has_student() const { return student_ != nullptr; }
  View view() const { return static_cast<View>(view_); }
  const ParticlesStudent* student() const { return student_.get(); }
  // The animated curve's value at the walker's place: the student's bezier_samples there (student
  // and difference views, when the student wrote it), else the walker's.
  std::span<const double> curve_value() const;

 private:
  void declare_controls();
  void reset();
  void simulate_frame();
  void sync_parameters();
  void rebuild_curve();
  void apply_curve_value();
  void record_statistics();
  void ensure_tails();
  void pick_bouncing();
  curves::Method curve_method() const { return curve_method_ ? curves::Method::Forward : curves::Method::Direct; }

  std::unique_ptr<particles::ParticleSystem> system_;
  DrawStatistics draw_statistics_;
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
  int dragged_ = -1;
  Vec3d drag_offset_;

  Appearance appearance_;
  ParticlesCamera camera_;
  ParticleColors colors_;
  std::vector<float> tails_;

  // The Bézier animation (particles/curve_animation.h).
  double k1_ = particles::ParticleParameters{}.k1;  // the user's k1 (the control); simulated: scaled
  double k1_reference_ = 1;                         // mean |column 6| of the curve's input sets
  std::string curve_path_;
  std::unique_ptr<curves::BezierCurve> curve_;
  std::unique_ptr<curves::CurveWalker> walker_;
  bool animate_curve_ = true;
  bool show_curve_ = false;
  bool show_construction_ = false;
  double t_increment_ = particles::kDefaultCurveIncrement;
  int curve_method_ = 1;      // 0 direct, 1 forward differences
  double forward_error_ = 0;  // |forward − direct| at the current sample
  std::string curve_message_;

  ParticleInspector inspector_;
  int inspected_ = -1;          // the inspect.particle control; follows inspector_ when picked otherwise
  bool pick_bouncing_ = false;  // inspect.pick asked before the warm-up

  History history_;
  double step_ms_ = 0;

  std::unique_ptr<ParticlesStudent> student_;
  int view_ = static_cast<int>(View::student);
};

}  // namespace cglab
