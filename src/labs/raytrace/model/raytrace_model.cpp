// See raytrace_model.h. The controls, scene discovery and loading, the orbit, the scheduling of
// the progressive render per update, the readout and the dump.
#include "labs/raytrace/model/raytrace_model.h"

#include <algorithm>
#include <cstdio>

#include "core/counted.h"
#include "core/error.h"
#include "core/math/orbit.h"
#include "core/memory_budget.h"
#include "core/text_input.h"
#include "raytrace/nff_parser.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_parser.h"
#include "spd/scene_cache.h"

namespace cglab {

namespace fs = std::filesystem;
using namespace raytrace;

namespace {

constexpr double kOrbitStep = 10;     // degrees per orbit action
constexpr double kMaxElevation = 85;  // degrees: the camera.elevation range
constexpr double kMinDistance = 0.05, kMaxDistance = 20;

}  // namespace

RaytraceModel::RaytraceModel(LabContext context) : LabModel(std::move(context)) {
  if (!context_.student_library.empty()) {
    student_ = std::make_unique<RaytraceStudent>(context_.student_library, context_.student_runner);
    view_ = static_cast<int>(View::student);
  }
  scenes_ = spd::scene_catalog(context_.paths.scene_dirs);
  for (const auto& entry : scenes_) scene_names_.push_back(entry.name);
  if (scene_names_.empty()) scene_names_.push_back("(no scenes found)");
  for (std::size_t i = 0; i < scene_names_.size(); ++i)
    if (scene_names_[i] == "spheres.scene") scene_index_ = static_cast<int>(i);
  declare_controls();
  load_selected(Failure::kept);  // the window opens with the error shown; a command sets its own scene
}

void RaytraceModel::declare_controls() {
  controls_
      .choice("scene", &scene_index_, scene_names_,
              "scene: the files in the scene folders (`cglab paths` lists them), then the SPD scenes, generated on "
              "first use")
      .changed([this] { load_selected(Failure::rethrown); });
  std::vector<std::string> views = {"color", "ids", "normals", "depth"};
  if (student_) views.insert(views.end(), {"reference", "student", "difference"});
  controls_
      .choice("view", &view_, views,
              student_ ? "what the image shows; with --student also cglab's render (reference), the image your "
                         "functions trace (student) or where the two differ (difference: red the hit, yellow the "
                         "colour; the ring marks the first diverging pixel)"
                       : "what the image shows")
      .changed([this] { image_dirty_ = true; });
  auto orbit = [this] { restart(); };
  controls_
      .number("camera.azimuth", &azimuth_, -180, 180, "orbit about the up vector through the look-at point (degrees)")
      .changed(orbit);
  controls_.number("camera.elevation", &elevation_, -kMaxElevation, kMaxElevation, "orbit up/down (degrees)")
      .changed(orbit);
  controls_
      .number("camera.distance", &distance_scale_, kMinDistance, kMaxDistance, "eye distance relative to the file's")
      .with_log_scale()
      .changed(orbit);
  controls_.integer("passes", &max_passes_, 1, 1024,
                    "refinement passes: the first casts one ray per pixel center, each further one 4 stratified "
                    "samples (cglab shot: the first pass, complete)");
  controls_.integer("threads", &threads_, 0, 256, "render threads (0: all cores)");
  controls_.number("budget_ms", &budget_ms_, 0, 1000,
                   "work time per frame in ms, drawing included: rendering gets what the last frame's drawing left (0: "
                   "a whole pass per frame; cglab shot ignores it)");
  controls_.integer("scale", &scale_percent_, 5, 200, "render size in percent of the scene's image size")
      .changed([this] { restart(); });
  controls_.boolean("bvh", &bvh_overlay_, "draw the top levels of the BVH over the image");
  controls_.integer("bvh.levels", &bvh_levels_, 1, 16, "BVH levels drawn by the overlay");
  controls_
      .boolean(
          "inspector", &inspector_on_,
          "pixel inspector: a click shows the pixel's ray tree and its illumination terms (dragging orbits when off)")
      .changed([this] {
        if (!inspector_on_) inspector_.clear();
      });

  controls_.action("reload", "r", "read the scene file again", [this] { load_selected(Failure::rethrown); });
  auto step_scene = [this](int d) {
    const int n = static_cast<int>(scene_names_.size());
    controls_.set("scene", std::to_string(((scene_index_ + d) % n + n) % n));
  };
  controls_.action("next-scene", "n", "the next scene file", [step_scene] { step_scene(1); });
  controls_.action("prev-scene", "p", "the previous scene file", [step_scene] { step_scene(-1); });
  auto nudge = [this](const char* key, double value) { controls_.set(key, format_number(value)); };
  controls_.action("orbit-left", "Left", "orbit 10 degrees left",
                   [this, nudge] { nudge("camera.azimuth", std::max(-180.0, azimuth_ - kOrbitStep)); });
  controls_.action("orbit-right", "Right", "orbit 10 degrees right",
                   [this, nudge] { nudge("camera.azimuth", std::min(180.0, azimuth_ + kOrbitStep)); });
  controls_.action("orbit-up", "Up", "orbit 10 degrees up",
                   [this, nudge] { nudge("camera.elevation", std::min(kMaxElevation, elevation_ + kOrbitStep)); });
  controls_.action("orbit-down", "Down", "orbit 10 degrees down",
                   [this, nudge] { nudge("camera.elevation", std::max(-kMaxElevation, elevation_ - kOrbitStep)); });
  controls_.action("zoom-in", "+", "move the eye 20% closer",
                   [this, nudge] { nudge("camera.distance", std::max(kMinDistance, distance_scale_ / 1.25)); });
  controls_.action("zoom-out", "-", "move the eye 25% farther",
                   [this, nudge] { nudge("camera.distance", std::min(kMaxDistance, distance_scale_ * 1.25)); });
  controls_.action("reset-camera", "Home", "the scene file's own camera", [this] {
    azimuth_ = elevation_ = 0;
    distance_scale_ = 1;
    restart();
  });
  const int view_count = static_cast<int>(views.size());
  controls_.action("next-view", "v", student_ ? "cycle the views" : "cycle color / ids / normals / depth",
                   [this, view_count] { controls_.set("view", std::to_string((view_ + 1) % view_count)); });
  controls_.action("toggle-bvh", "b", "BVH overlay on/off", [this] { bvh_overlay_ = !bvh_overlay_; });
  controls_.action("toggle-inspector", "i", "pixel inspector on/off (then click a pixel)",
                   [this] { controls_.set("inspector", inspector_on_ ? "off" : "on"); });
  controls_.action_with_argument(
      "inspect", "I,J",
      "inspect pixel (I, J) of the image (I from the left, J from the bottom), as `cglab raytrace explain --pixel I,J`",
      [this](std::string_view argument) {
        const auto fields = split_tokens(argument, ',');
        const auto i = fields.size() == 2 ? parse_integer(fields[0], 0, 1 << 20) : std::nullopt;
        const auto j = fields.size() == 2 ? parse_integer(fields[1], 0, 1 << 20) : std::nullopt;
        if (!i || !j)
          throw Error("inspect expects two comma-separated integers I,J (0 or more), found " + quote_token(argument));
        inspect_pixel(static_cast<int>(*i), static_cast<int>(*j));
      });
  controls_
      .action_with_argument("open-scene", "PATH",
                            "read a scene file (.scene or NFF) into the scene list and render it; one that does not "
                            "parse leaves the scene as it was",
                            [this](std::string_view path) { open_scene(std::string(path)); })
      .reads_file()
      .file_chooser({".scene", ".nff"})
      .labelled("Open scene...");
  constexpr double kRayRange = 1e4;
  const auto recast = [this] {  // a zero direction takes the ray away (only cast-ray itself refuses it)
    if (user_ray_ && ray_direction_ == Vec3d{0, 0, 0}) user_ray_.reset();
    if (user_ray_) cast_user_ray();
  };
  controls_.vector3("ray.origin", &ray_origin_, -kRayRange, kRayRange, "origin o of the ray cast-ray casts")
      .changed(recast);
  controls_
      .vector3("ray.direction", &ray_direction_, -kRayRange, kRayRange,
               "direction d of the ray cast-ray casts (not normalised: roots are in units of d)")
      .changed(recast);
  controls_.action("cast-ray", "c",
                   "cast the ray o + t d of ray.origin and ray.direction: each object's discriminant, roots and "
                   "hit, as `cglab raytrace ray`, and draw it",
                   [this] { cast_user_ray(); });
  controls_.action("clear-ray", "", "take the cast ray away", [this] { user_ray_.reset(); });
  // The last key declared: the dialog it opens takes the keyboard (for the path) until closed.
  controls_.chooser("choose-scene", "o", "open-scene");
  controls_.mouse(
      "left-drag",
      "orbit the eye about the look-at point (re-renders progressively); inspector on: scrub the inspected pixel");
  controls_.mouse("left-click",
                  "inspector on: explain the pixel under the pointer (ray tree over the image, terms in the panel)");
  controls_.mouse("wheel", "move the eye closer or farther");
}

std::unique_ptr<Scene> RaytraceModel::read_entry(const spd::SceneEntry& entry, fs::path& file) const {
  if (!entry.file.empty() || entry.generator == nullptr) {
    file = entry.file;
    return std::make_unique<Scene>(load_scene(file.string()));
  }
  spd::CachedScene cached;
  try {
    cached = spd::cached_scene(*entry.generator, context_.paths.spd_cache_dir, context_.paths.spd_cache_root);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(entry.name, 0, e.what());  // bad input (the cache), not bad usage
  }
  file = cached.file;
  return std::make_unique<Scene>(parse_nff_text(file.string(), std::move(cached.text)));
}

void RaytraceModel::load_selected(Failure failure) {
  if (scenes_.empty()) {
    error_ = "no scenes found";
    return;
  }
  const int chosen = std::clamp(scene_index_, 0, static_cast<int>(scenes_.size()) - 1);
  fs::path file;
  try {
    std::unique_ptr<Scene> scene = read_entry(scenes_[static_cast<std::size_t>(chosen)], file);
    adopt(std::move(scene), file);
    loaded_index_ = chosen;
  } catch (const Error& e) {
    error_ = std::string("cglab: ") + e.what();  // keep showing the previous scene
    if (chosen == loaded_index_ || loaded_index_ < 0) {
      load_failure_ = std::current_exception();  // what is selected is not what is shown
      // The scene shown (or none yet) failed to reload: read it again once its file changes.
      loaded_file_ = file;
      std::error_code ec;
      loaded_time_ = fs::last_write_time(file, ec);
    } else {
      scene_index_ = loaded_index_;  // the selection stays with the scene shown
    }
    if (failure == Failure::rethrown) throw;
  }
}

void RaytraceModel::set_offline(bool offline) {
  offline_ = offline;
  if (!offline || lowered_from_percent_ == 0) return;
  scale_percent_ = lowered_from_percent_;
  lowered_from_percent_ = 0;
  budget_note_.clear();
  refit_pending_ = true;
}

void RaytraceModel::adopt(std::unique_ptr<Scene> scene, const fs::path& file) {
  fit_render_to_budget(scene->camera);  // before anything of the old scene is replaced
  auto accel = std::make_unique<Accelerator>(*scene);
  accel_ = std::move(accel);  // the old accelerator refers to the old scene: replace it first
  scene_ = std::move(scene);
  file_camera_ = scene_->camera;
  error_.clear();
  load_failure_ = nullptr;
  loaded_file_ = file;
  std::error_code ec;
  loaded_time_ = fs::last_write_time(file, ec);
  if (user_ray_) cast_user_ray();
  restart();
}

void RaytraceModel::open_scene(const std::string& path) {
  std::unique_ptr<Scene> scene;
  try {
    scene = std::make_unique<Scene>(load_scene(path));
  } catch (const Error& e) {
    error_ = std::string("cglab: ") + e.what();
    throw;
  }
  // The list holds each file once: a file already listed (by its canonical path) is selected.
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
  int index = -1;
  for (std::size_t i = 0; i < scenes_.size() && index < 0; ++i)
    if (!scenes_[i].file.empty() && fs::weakly_canonical(scenes_[i].file, ec) == canonical) index = static_cast<int>(i);
  if (index < 0) {
    if (scenes_.empty()) scene_names_.clear();  // the "(no scenes found)" placeholder
    std::string name = canonical.filename().string();
    if (std::find(scene_names_.begin(), scene_names_.end(), name) != scene_names_.end()) name = canonical.string();
    scenes_.push_back({name, canonical, nullptr});
    scene_names_.push_back(name);
    controls_.set_choice_options("scene", scene_names_);
    index = static_cast<int>(scenes_.size()) - 1;
  }
  adopt(std::move(scene), canonical);
  scene_index_ = loaded_index_ = index;
}

void RaytraceModel::fit_render_to_budget(const Camera& camera) {
  const auto bytes = [&camera](int percent) {
    const auto side = [percent](int size) { return static_cast<std::uint64_t>(std::max(2, size * percent / 100)); };
    return memory_product(memory_product(side(camera.width), side(camera.height)), kRenderBytesPerPixel);
  };
  if (bytes(scale_percent_) <= memory_budget()) return;
  const auto size = [&camera](int percent) {
    return std::to_string(std::max(2, camera.width * percent / 100)) + "x" +
           std::to_string(std::max(2, camera.height * percent / 100));
  };
  if (offline_) check_memory(bytes(scale_percent_), "a " + size(scale_percent_) + " render");
  const int requested = scale_percent_;
  while (scale_percent_ > 5 && bytes(scale_percent_) > memory_budget()) --scale_percent_;
  check_memory(bytes(scale_percent_), "a " + size(scale_percent_) + " render");  // not even at 5 %
  if (lowered_from_percent_ == 0) lowered_from_percent_ = requested;
  budget_note_ = "scale " + std::to_string(requested) + "% lowered to " + std::to_string(scale_percent_) +
                 "% by the memory budget (--max-memory)";
}

void RaytraceModel::apply_orbit() {
  const Camera& f = file_camera_;
  Camera c = f;
  // Unorbited, the eye is the file's bit for bit: the lab's pixels and explanations are then the
  // command line's exactly (`raytrace render`, `raytrace explain`).
  if (azimuth_ != 0 || elevation_ != 0 || distance_scale_ != 1)
    c.eye = orbit_eye(f.center, f.up, f.eye - f.center, azimuth_, elevation_, distance_scale_, kMaxElevation);
  c.width = std::max(2, f.width * scale_percent_ / 100);
  c.height = std::max(2, f.height * scale_percent_ / 100);
  scene_->camera = c;
}

void RaytraceModel::restart() {
  if (!scene_) return;
  fit_render_to_budget(file_camera_);
  apply_orbit();
  render_.restart(scene_->camera.width, scene_->camera.height);
  if (student_) student_->restart(*scene_);
  image_dirty_ = true;
  inspector_.refresh(*scene_, *accel_);
}

void RaytraceModel::update(double dt) {
  if (offline_ && load_failure_) std::rethrow_exception(load_failure_);
  if (offline_ && refit_pending_) {
    refit_pending_ = false;
    restart();  // offline, a render over the budget is refused here
  }
  reload_check_ += dt;
  if (reload_check_ >= 0.5 && !loaded_file_.empty()) {
    reload_check_ = 0;
    std::error_code ec;
    const auto t = fs::last_write_time(loaded_file_, ec);
    if (!ec && t != loaded_time_) load_selected(Failure::kept);  // the error is shown; the frame goes on
  }
  const double work_start = context_.seconds();
  if (scene_ && student_ && !student_->done()) {
    student_->advance(*scene_, *accel_, offline_ ? 0.0 : budget_ms_ / 1000.0, [this] { return context_.seconds(); });
    image_dirty_ = true;
  }
  if (!scene_ || render_.done()) {
    measure_rate(dt, 0, 0);
    last_render_seconds_ = -1;  // the next frame's dt may hold a wait for input: not drawing time
    return;
  }
  // budget_ms is the frame's: what the rest of the last frame took (the image made of the frame,
  // its drawing, the panel) and the student's trace of this one come off the render's share, which
  // keeps a quarter of it so that the image still refines when the drawing alone is over budget
  // (the status then says so).
  const double frame_budget = budget_ms_ / 1000.0;
  if (last_render_seconds_ >= 0) drawing_seconds_ = std::max(0.0, dt - last_render_seconds_);
  const double start = context_.seconds(), student_seconds = start - work_start;
  ProgressiveRender::Budget budget;
  budget.passes = passes();
  budget.threads = resolve_threads(threads_);
  budget.pool = context_.pool;  // the app's pool; null: the calling thread alone
  budget.seconds =
      offline_ ? 0.0
               : std::max(frame_budget - drawing_seconds_ - student_seconds, frame_budget / 4);  // 0: a whole pass
  budget.clock = [this] { return context_.seconds(); };
  const RayStats stats = render_.advance(Tracer(*scene_, *accel_), RayCamera(scene_->camera), budget);
  total_stats_ += stats;
  image_dirty_ = true;
  last_render_seconds_ = context_.seconds() - work_start;  // the update's own work, the student's included
  measure_rate(dt, context_.seconds() - start, stats.total());
}

void RaytraceModel::measure_rate(double dt, double spent, std::uint64_t rays) {
  // The readout is the tracer's speed: rays per second spent tracing (not per frame, which also
  // draws), averaged over about a second of frames, and shown from the first frame on.
  window_rays_ += rays;
  window_seconds_ += std::max(dt, spent);
  if (window_rays_ > 0) window_trace_seconds_ += spent;
  if (window_trace_seconds_ > 0 && (window_seconds_ >= 1.0 || mrays_per_second_ == 0))
    mrays_per_second_ = static_cast<double>(window_rays_) / window_trace_seconds_ / 1e6;
  if (window_seconds_ >= 1.0) {
    window_seconds_ = window_trace_seconds_ = 0;
    window_rays_ = 0;
  }
}

const std::vector<std::uint8_t>& RaytraceModel::image() {
  if (image_dirty_) {
    if (shows_student())
      image_ = view() == View::student ? student_->student_image() : student_->difference_image();
    else
      image_ = raytrace_image(render_.frame(), view() == View::reference ? RaytraceImageView::color
                                                                         : static_cast<RaytraceImageView>(view_));
    image_dirty_ = false;
  }
  return image_;
}

void RaytraceModel::orbit_by_drag(double dx, double dy) {
  double azimuth = azimuth_, elevation = elevation_;
  cglab::orbit_by_drag(azimuth, elevation, dx, dy, kMaxElevation);
  controls_.set("camera.azimuth", format_number(azimuth));
  controls_.set("camera.elevation", format_number(elevation));
}

void RaytraceModel::zoom_by_scroll(double notches) {
  controls_.set("camera.distance",
                format_number(cglab::zoom_by_scroll(distance_scale_, notches, kMinDistance, kMaxDistance)));
}

void RaytraceModel::inspect_pixel(int i, int j) {
  if (!scene_) throw Error("inspect: no scene loaded");
  inspector_.pick(*scene_, *accel_, i, j);
  inspector_on_ = true;
}

std::vector<RaySegment> RaytraceModel::inspected_segments() const {
  if (!inspected() || !scene_) return {};
  const Camera& c = scene_->camera;
  return ray_tree_segments(inspected()->samples.front(), 100 * length(c.eye - c.center));
}

std::vector<RaySegment> RaytraceModel::divergence_segments(bool students) const {
  if (!student_ || !student_->divergence() || !scene_) return {};
  const Camera& c = scene_->camera;
  const double miss = 100 * length(c.eye - c.center);
  const auto& d = *student_->divergence();
  return students ? student_ray_segments(d.student, miss) : ray_tree_segments(d.reference.samples.front(), miss);
}

void RaytraceModel::cast_user_ray() {
  if (ray_direction_ == Vec3d{0, 0, 0}) throw Error("cast-ray: ray.direction must not be zero");
  if (scene_) user_ray_ = raytrace::cast_user_ray(*scene_, ray_origin_, ray_direction_);
}

std::string RaytraceModel::status() const {
  if (!scene_) return error_.empty() ? "no scene" : error_;
  const Frame& frame = render_.frame();
  char text[256];
  std::snprintf(text, sizeof text, "%s: %s, %dx%d, pass %d/%d%s, %.2f Mrays/s",
                scene_names_[static_cast<std::size_t>(scene_index_)].c_str(),
                counted(scene_->object_count, "object").c_str(), frame.width, frame.height,
                std::min(render_.pass() + 1, passes()), passes(), render_.done() ? " (done)" : "", mrays_per_second_);
  std::string line = text;
  if (!budget_note_.empty()) line += " | " + budget_note_;
  if (!offline_ && !render_.done() && budget_ms_ > 0 && drawing_seconds_ * 1000 > budget_ms_ * 0.75) {
    std::snprintf(text, sizeof text,
                  " | frames over budget_ms %.0f: drawing the image alone takes %.0f ms (rendering keeps %.0f ms; a "
                  "lower scale is faster)",
                  budget_ms_, drawing_seconds_ * 1000, budget_ms_ / 4);
    line += text;
  }
  if (student_) {
    line += " | student: ";
    if (const auto& d = student_->divergence())
      line += d->message;
    else
      line += student_->done() ? "every pixel agrees with the rule"
                               : std::to_string(student_->rows_done()) + " rows traced, no divergence yet";
  }
  return error_.empty() ? line : line + " | " + error_;
}

void RaytraceModel::inspect(JsonWriter& json) const {
  json.key("scene").value(scene_names_[static_cast<std::size_t>(scene_index_)]);
  if (!scene_) return;
  const Camera& c = scene_->camera;
  json.key("camera")
      .begin_object()
      .key("eye")
      .value(c.eye)
      .key("center")
      .value(c.center)
      .key("up")
      .value(c.up)
      .end_object();
  json.key("size").begin_array().value(c.width).value(c.height).end_array();
  json.key("pass").value(render_.pass()).key("passes").value(passes()).key("done").value(render_.done());
  json.key("inspector");
  if (inspected())
    write_json(json, *inspected());
  else
    json.null();
  if (user_ray_) {
    json.key("user_ray");
    write_json(json, *user_ray_);
  }
  if (student_) {
    json.key("student").begin_object().key("library").value(context_.student_library);
    json.key("notes").begin_array();
    for (const auto& note : student_->notes()) json.value(note);
    json.end_array().key("rows_done").value(student_->rows_done()).key("done").value(student_->done());
    json.key("differing_pixels").value(student_->differing_pixels());
    json.key("divergence");
    if (const auto& d = student_->divergence())
      json.begin_object()
          .key("pixel")
          .begin_array()
          .value(d->i)
          .value(d->j)
          .end_array()
          .key("message")
          .value(d->message)
          .end_object();
    else
      json.null();
    json.end_object();
  }
}

}  // namespace cglab
