// Lab 4 (Assignment 4), the GL-free half: the scene — a file of the scene
// folders or an SPD generator (spd/scene_catalog.h), reloaded when its file changes — the orbit
// camera (core/math/orbit.h), the progressive render (raytrace/progressive_render.h) within a time
// budget from the context's clock, the image of the chosen view, the Mrays/s readout and the pixel
// inspector. The view (labs/raytrace/raytrace_view.h) only draws it.
#pragma once

#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "labs/lab_model.h"
#include "labs/raytrace/model/pixel_inspector.h"
#include "labs/raytrace/model/raytrace_image.h"
#include "labs/raytrace/model/raytrace_student.h"
#include "raytrace/accelerator.h"
#include "raytrace/progressive_render.h"
#include "raytrace/scene.h"
#include "raytrace/user_ray.h"
#include "spd/scene_catalog.h"

namespace cglab {

class RaytraceModel final : public LabModel {
 public:
  explicit RaytraceModel(LabContext context);

  void update(double dt) override;
  bool animating() const override { return scene_ && (!render_.done() || (student_ && !student_->done())); }
  std::string status() const override;
  // Offline (cglab shot): each update that finds the image unfinished renders its first pass — one
  // ray per pixel center, the picture of `cglab raytrace render --spp 1` — completely, regardless
  // of budget_ms, and the refinement passes are left to the window.
  // A headless run cannot show an error and go on: the scene shown must be the one selected, at
  // the scale asked for. So offline, a scale lowered to fit the memory budget before is asked for
  // again, and the first update throws (once --set, --input and the replay's first events had
  // their chance to choose another scene) the selected scene's load failure (an InputError naming
  // the file) or the render's estimate over the budget (a MemoryBudgetError, exit 2).
  void set_offline(bool offline) override;
  void inspect(JsonWriter& json) const override;

  // The scene as loaded, with the orbited camera (null until one loaded); the panel edits its
  // lights and materials in place and then calls scene_edited().
  raytrace::Scene* scene() { return scene_.get(); }
  const raytrace::Scene* scene() const { return scene_.get(); }
  const raytrace::Accelerator* accelerator() const { return accel_.get(); }
  void scene_edited() { restart(); }
  // The last scene file that did not parse, as `cglab: FILE:LINE: message`; empty after one did.
  const std::string& error() const { return error_; }
  // Choosing a scene (`--set scene=`, the panel, n/p, a replay) or reloading it reads its file; one
  // that does not load leaves the last good scene shown *and selected* (scene() and the `scene`
  // parameter agree), error() says why, and the Error is rethrown, so that a headless run whose
  // requested scene could not be reached fails (docs/hardening.md) and the window shows it.
  // Open scene… (the `open-scene:PATH` action, key o through its chooser): reads a .scene or NFF
  // file; parsed, it joins the scene list (or selects its entry there), becomes the scene and the
  // render starts again from its first pass. A file that does not parse leaves the scene as it
  // was: error() says why, and the Error is rethrown for the chooser and the command line.
  void open_scene(const std::string& path);

  const raytrace::Frame& frame() const { return render_.frame(); }
  // The RGB8 image of the chosen view (rows bottom-up), made again only after the frame changed.
  const std::vector<std::uint8_t>& image();
  const raytrace::RayStats& total_stats() const { return total_stats_; }
  bool bvh_overlay() const { return bvh_overlay_; }
  int bvh_levels() const { return bvh_levels_; }

  // Mouse gestures, in window pixels (y up): orbit by the one rule, zoom by wheel notches.
  void orbit_by_drag(double dx, double dy);
  void zoom_by_scroll(double notches);

  // The pixel inspector: on, a click picks a pixel (image pixels, j from the bottom).
  bool inspector_on() const { return inspector_on_; }
  void inspect_pixel(int i, int j);
  const std::optional<raytrace::PixelExplanation>& inspected() const { return inspector_.explanation(); }
  // The picked pixel's ray tree as segments; misses drawn 100 eye distances long.
  std::vector<RaySegment> inspected_segments() const;

  // A ray the user types (Assignment 4 Part I (1)): `ray.origin` and `ray.direction`, cast by the
  // `cast-ray` action exactly as `cglab raytrace ray` casts it (raytrace/user_ray.h); cast again
  // when either changes or another scene loads, until `clear-ray`.
  const std::optional<raytrace::UserRay>& user_ray() const { return user_ray_; }

  // With a student's library (LabContext::student_library, docs/exercises.md): `view` gains
  // reference (cglab's render, as color), student (the image the student's functions trace, one
  // ray per pixel centre) and difference (raytrace_student.h's difference image); the student and
  // difference views mark the first diverging pixel and draw both its ray trees.
  enum class View { color = 0, ids, normals, depth, reference, student, difference };
  View view() const { return static_cast<View>(view_); }
  const RaytraceStudent* student() const { return student_.get(); }
  bool shows_student() const { return student_ && (view() == View::student || view() == View::difference); }
  // The divergence's two ray trees as segments (cglab's, the student's); empty without one.
  std::vector<RaySegment> divergence_segments(bool students) const;

 private:
  void declare_controls();
  // Loads the selected scene; on failure restores the selection of the scene still shown and, with
  // Failure::rethrown, throws (an InputError naming the file).
  enum class Failure { kept, rethrown };
  void load_selected(Failure failure);
  // The scene file of an entry, read (an SPD scene through its cache, spd/scene_cache.h).
  std::unique_ptr<raytrace::Scene> read_entry(const spd::SceneEntry& entry, std::filesystem::path& file) const;
  // The render size for `camera` at the scale must fit the memory budget: offline (cglab shot) a
  // larger one is refused (MemoryBudgetError); in a window the scale is lowered until it fits.
  void fit_render_to_budget(const raytrace::Camera& camera);
  // Makes `scene`, read from `file`, the current scene.
  void adopt(std::unique_ptr<raytrace::Scene> scene, const std::filesystem::path& file);
  void restart();      // the camera or the scene changed: render again from the first pass
  void apply_orbit();  // scene camera = file camera orbited by azimuth/elevation/distance, scaled
  int passes() const { return offline_ ? 1 : max_passes_; }  // the passes this image gets
  void measure_rate(double dt, double spent, std::uint64_t rays);
  void cast_user_ray();

  std::vector<spd::SceneEntry> scenes_;
  std::vector<std::string> scene_names_;
  int scene_index_ = 0;
  int loaded_index_ = -1;              // the entry whose scene is shown (-1: none yet)
  std::filesystem::path loaded_file_;  // the file read for the current scene (for reload on change)
  std::filesystem::file_time_type loaded_time_{};
  double reload_check_ = 0;
  std::string error_;
  std::exception_ptr load_failure_;  // why the selected scene is not the one shown (null: it is)

  std::unique_ptr<raytrace::Scene> scene_;
  std::unique_ptr<raytrace::Accelerator> accel_;
  raytrace::Camera file_camera_;
  double azimuth_ = 0, elevation_ = 0, distance_scale_ = 1;

  int view_ = 0;         // RaytraceImageView
  int max_passes_ = 16;  // pass 0: one ray per pixel center; each further pass adds 4 samples
  int threads_ = 0;
  double budget_ms_ = 30;
  bool offline_ = false;
  int scale_percent_ = 100;       // render size relative to the scene's image
  std::string budget_note_;       // why the scale was lowered, for the status line
  int lowered_from_percent_ = 0;  // the scale asked for before the budget lowered it (0: not lowered)
  bool refit_pending_ = false;    // offline with the scale asked for again: fit it at the next update
  bool bvh_overlay_ = false;
  int bvh_levels_ = 3;
  bool inspector_on_ = false;

  raytrace::ProgressiveRender render_;
  std::vector<std::uint8_t> image_;
  bool image_dirty_ = true;
  PixelInspector inspector_;
  Vec3d ray_origin_{0, 1, 6}, ray_direction_{0, 0, -1};
  std::optional<raytrace::UserRay> user_ray_;

  // Throughput over the last second for the status line.
  double window_seconds_ = 0, window_trace_seconds_ = 0;
  std::uint64_t window_rays_ = 0;
  double mrays_per_second_ = 0;
  raytrace::RayStats total_stats_;
  std::unique_ptr<RaytraceStudent> student_;
};

}  // namespace cglab
