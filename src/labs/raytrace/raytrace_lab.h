// Lab 4 (Assignment 4): the ray tracer in a window. The image of src/raytrace is shown through
// glDrawPixels only (debug group `image`), refined progressively: tiles appear as they finish,
// then more stratified samples per pixel accumulate while the lab is idle. The scene comes from
// the scene folders (core/data_paths.h) or one of the SPD generators (spd/scene_catalog.h) and is
// reloaded when its file changes; the camera orbits the
// look-at point (drag, wheel, or actions); views of color, object ids, normals and depth; a BVH
// overlay (its top levels as GL lines in the same camera); Mrays/s in the status line.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "labs/lab.h"
#include "raytrace/accelerator.h"
#include "raytrace/renderer.h"
#include "raytrace/scene.h"
#include "spd/scene_catalog.h"

namespace cglab {

class RaytraceLab final : public Lab {
 public:
  RaytraceLab();

  void setup() override;
  void update(double dt) override;
  void draw(int width, int height) override;
  void panel() override;
  bool mouse(const MouseEvent& event) override;
  bool animating() const override;
  std::string status() const override;
  // Offline (cglab shot): each update that finds the image unfinished renders its first pass — one
  // ray per pixel center, the picture of `cglab raytrace render --spp 1` — completely, regardless
  // of budget_ms, and the refinement passes are left to the window.
  void set_offline(bool offline) override { offline_ = offline; }

 private:
  enum View { kColor = 0, kIds, kNormals, kDepth };

  void load_selected();
  void restart();          // the camera or the scene changed: render again from the first pass
  void apply_orbit();      // camera_ = file camera orbited by azimuth/elevation/distance
  void render_some(double budget_seconds);
  int passes() const { return offline_ ? 1 : max_passes_; }  // the passes this image gets
  void refresh_pixels();   // frame_ → the RGB8 pixels of the current view
  void draw_bvh_overlay(int x0, int y0, double zoom) const;

  std::vector<spd::SceneEntry> scenes_;
  std::filesystem::path loaded_file_;  // the file read for the current scene (for reload on change)
  std::vector<std::string> scene_names_;
  int scene_index_ = 0;
  std::filesystem::file_time_type loaded_time_{};
  double reload_check_ = 0;
  std::string error_;

  std::unique_ptr<raytrace::Scene> scene_;
  std::unique_ptr<raytrace::Accelerator> accel_;
  raytrace::Camera file_camera_;
  double azimuth_ = 0, elevation_ = 0, distance_scale_ = 1;

  int view_ = kColor;
  int max_passes_ = 16;  // pass 0: one ray per pixel center; each further pass adds 4 samples
  int threads_ = 0;
  double budget_ms_ = 30;
  bool offline_ = false;
  int scale_percent_ = 100;  // render size relative to the scene's image
  bool bvh_overlay_ = false;
  int bvh_levels_ = 3;

  raytrace::Frame frame_;
  std::vector<raytrace::Tile> tiles_;
  int pass_ = 0;
  std::size_t next_tile_ = 0;
  bool done_ = false;
  std::vector<std::uint8_t> pixels_;
  bool pixels_dirty_ = true;

  // Throughput over the last second for the status line.
  double window_seconds_ = 0, window_trace_seconds_ = 0;
  std::uint64_t window_rays_ = 0;
  double mrays_per_second_ = 0;
  raytrace::RayStats total_stats_;

  bool dragging_ = false;
  double drag_x_ = 0, drag_y_ = 0;
};

std::unique_ptr<Lab> make_raytrace_lab(const LabContext& context);

}  // namespace cglab
