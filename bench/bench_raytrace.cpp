// `cglab bench raytrace` (docs/reference.md, "Benchmarks"). Workload: n spheres with
// centers uniform in the cube [−1, 1]³ (seeded), radius 0.4·n^(−1/3) (so every n has the same
// packing density, 3.4 % of the cube's volume: the same local structure, finer), seen from (0, 0, 3.5) toward the
// origin through glFrustum(−0.45, 0.45, −0.45, 0.45, 1): 1024² eye rays, closest hit only.
//   primary-10k-spheres        rays/s, threads 1 and all threads (tiles on the renderer's thread pool)
//   peer-embree-primary-10k-spheres   Embree 3 rtcIntersect1, one thread, the same rays and spheres
//   primary-1k-spheres / primary-1m-spheres   single thread, same rays: the cost growth with n
//   peer-embree-primary-1k-spheres / -1m-spheres   the same for Embree, as a yardstick
// Each figure is the best of 3 repetitions (5 for the thread comparison; the machine is shared);
// the note gives the spread, and the thread row its wall and CPU times and the load average.
//   spd-balls-2 … spd-balls-5   SPD's sphereflake at size factors 2 … 5 (92 … 66431 objects),
//     generated in memory (spd/), rendered by SPD's testing procedure (--spd: 513² corner rays,
//     reflections and shadows, depth 5) on one thread: all rays traced per second, against the
//     object count ("objects" in --json) — the scaling figure with SPD's own scene
// Each ours against Embree on one thread, passes alternating, the ratio and the per-ray
// breakdown (node visits, primitive tests) in our row's note:
//   dense-1k-spheres … dense-1m-spheres   dense random clouds (dense_cloud), nearly every ray hits
//   spd-teapot|gears|tetra|mount-triangles   SPD's triangle scenes against Embree's triangle mesh
//   lab-first-pass-spheres|mirrors|glass   the ray-tracing lab's first 640x480 pass on 2 threads (ms)
//   render-dense-1k-spheres … render-dense-1m-spheres   the render path (render(), trace_seconds, an
//     ambient-only material, ids kept) on the dense clouds, 1 and 2 threads, against Embree's
//     rtcIntersect1 writing each pixel's hit id
//   spd-render-balls … spd-render-tree   whole --spd renders of the seven SPD scenes, 1 and 2 threads
// --quick: 256² rays, 10^3 and 10^5 spheres for the scaling rows, 64² pixels for the SPD rows. Repetitions of compared
// configurations alternate (see bench_raytrace). --only SUBSTRING runs
// just the groups of rows whose names contain it. Built into cglab-bench, not cglab (src/app/CMakeLists.txt).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <initializer_list>
#include <type_traits>
#include <utility>

#include <sstream>

#include "app/lab_session.h"
#include "bench/bench.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/math/orbit.h"
#include "core/rng.h"
#include "core/text_input.h"
#include "core/thread_pool.h"
#include "raytrace/accelerator.h"
#include "raytrace/camera.h"
#include "raytrace/nff_parser.h"
#include "raytrace/progressive_render.h"
#include "raytrace/renderer.h"
#include "raytrace/scene_parser.h"
#include "spd/generators.h"
#include "spd/scene_catalog.h"

#ifdef CGLAB_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace cglab {

namespace {

using namespace raytrace;

// The world the benchmarks run in, as the app hands it to a lab (app/lab_session.h): its data
// paths (where the lab's scenes are found) and its thread pool (where the renderer's tiles run).
const LabContext& bench_context() {
  static const LabContext context = app_lab_context();
  return context;
}

// The clouds' view: resolution² pixels through glFrustum(−0.45, 0.45, −0.45, 0.45, 1) from
// (0, 0, eye_z) toward the origin.
void look_at_origin(Camera& camera, int resolution, double eye_z) {
  camera.width = camera.height = resolution;
  camera.left = camera.bottom = -0.45;
  camera.right = camera.top = 0.45;
  camera.near = 1;
  camera.eye = {0, 0, eye_z};
  camera.center = {0, 0, 0};
}

Scene sphere_cloud(int n, int resolution) {
  Scene s;
  s.materials.push_back({});
  Rng rng(20061107);
  const double r = 0.4 * std::cbrt(1.0 / n);
  for (int i = 0; i < n; ++i)
    s.spheres.push_back({{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}, r, ++s.object_count, 0});
  look_at_origin(s.camera, resolution, 3.5);
  return s;
}

// The dense clouds: n spheres with centers uniform in [−10, 10]³ and radii uniform in
// [0.05, 0.4]·(10⁴/n)^(1/3) (about 4.8 optical depths through the cube at every n: nearly every
// ray hits), seen from (0, 0, 25) through glFrustum(−0.45, 0.45, −0.45, 0.45, 1), whose view at
// the cube's near face lies inside it.
Scene dense_cloud(int n, int resolution) {
  Scene s;
  s.materials.push_back({});
  Rng rng(19);
  const double scale = std::cbrt(1e4 / n);
  for (int i = 0; i < n; ++i) {
    const Vec3d center{rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)};
    s.spheres.push_back({center, rng.uniform(0.05, 0.4) * scale, ++s.object_count, 0});
  }
  look_at_origin(s.camera, resolution, 25);
  return s;
}

// CPU time of the calling thread: unlike wall time it does not count the time the shared
// machine's other processes held the core, so single-thread ratios are steadier with it.
double thread_cpu_seconds() {
  timespec t{};  // wall time where there is no such clock (the page: WebAssembly has none)
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t) != 0) clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double best_rays_per_second = 0, worst_rays_per_second = INFINITY;
  double best_cpu_ns_per_ray = INFINITY;  // CPU time summed over the workers
  double best_wall_seconds = INFINITY, best_cpu_seconds = INFINITY;
  int runs = 0;
  std::uint64_t hits = 0;
  void add(double rays, double seconds, double cpu_seconds = INFINITY) {
    ++runs;
    best_rays_per_second = std::max(best_rays_per_second, rays / seconds);
    worst_rays_per_second = std::min(worst_rays_per_second, rays / seconds);
    best_cpu_ns_per_ray = std::min(best_cpu_ns_per_ray, 1e9 * cpu_seconds / rays);
    best_wall_seconds = std::min(best_wall_seconds, seconds);
    best_cpu_seconds = std::min(best_cpu_seconds, cpu_seconds);
  }
  std::string spread() const {
    char buf[128];
    if (std::isfinite(best_cpu_ns_per_ray))
      std::snprintf(buf, sizeof buf, "spread %.1f%% over %d runs; %.1f ns/ray of CPU time",
                    100 * (best_rays_per_second / worst_rays_per_second - 1), runs, best_cpu_ns_per_ray);
    else
      std::snprintf(buf, sizeof buf, "spread %.1f%% over %d runs",
                    100 * (best_rays_per_second / worst_rays_per_second - 1), runs);
    return buf;
  }
};

// Per-worker counters, one cache line each (workers on neighbouring slots must not share one).
struct alignas(64) WorkerSlot {
  std::uint64_t hits = 0;
  double cpu_seconds = 0;
};

template <typename F> double seconds_of(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One timed pass of closest-hit queries over the image, tiles on `threads` threads (the
// renderer's pool, for_each_tile); counts hits. Also returns, in *cpu_seconds, the CPU time all
// workers spent on tiles (each tile timed on its own thread's clock): equal totals for 1 and N
// threads mean the parallel version does no extra work, so its speed-up is N wherever N cores are
// free (the shared build machine rarely has them), and *process_cpu the process's CPU time over
// the pass (the tiles plus whatever the pool costs besides).
double trace_image_once(const Scene& scene, const Accelerator& accel, int threads, std::uint64_t* hit_count,
                        double* cpu_seconds = nullptr, double* process_cpu = nullptr) {
  const RayCamera camera(scene.camera);
  const auto tiles = make_tiles(scene.camera.width, scene.camera.height, 32);
  std::vector<WorkerSlot> slots(static_cast<std::size_t>(threads));
  const double process0 = process_cpu_seconds();
  const double s = seconds_of([&] {
    for_each_tile(*bench_context().pool, static_cast<int>(tiles.size()), threads, [&](int t, int worker) {
      const double cpu0 = thread_cpu_seconds();
      const Tile& tile = tiles[static_cast<std::size_t>(t)];
      std::uint64_t count = 0;
      for (int j = tile.y0; j < tile.y1; ++j)
        for (int i = tile.x0; i < tile.x1; ++i) count += accel.closest(camera.ray(i, j)).found();
      WorkerSlot& slot = slots[static_cast<std::size_t>(worker)];
      slot.hits += count;
      slot.cpu_seconds += thread_cpu_seconds() - cpu0;
    });
  });
  if (process_cpu) *process_cpu = process_cpu_seconds() - process0;
  *hit_count = 0;
  for (const auto& slot : slots) *hit_count += slot.hits;
  if (cpu_seconds) {
    *cpu_seconds = 0;
    for (const auto& slot : slots) *cpu_seconds += slot.cpu_seconds;
  }
  return s;
}

double pixels(const Scene& scene) { return static_cast<double>(scene.camera.width) * scene.camera.height; }

// One configuration of a comparison: a scene's eye rays on its accelerator on `threads` threads.
struct TracePasses {
  TracePasses(const Scene& s, const Accelerator& a, int n = 1) : scene(s), accel(a), threads(n) {}
  const Scene& scene;
  const Accelerator& accel;
  int threads;
  Timing timing;
  double best_process_cpu_seconds = INFINITY;  // the process's CPU time over the pass
};

// `reps` rounds of one timed pass of each configuration in turn (then `between`, e.g. a peer's
// pass, if given): the repetitions alternate, so that a change in the shared machine's load hits
// every side of a ratio alike.
void alternate_passes(int reps, std::initializer_list<TracePasses*> configurations,
                      const std::function<void()>& between = {}) {
  for (int rep = 0; rep < reps; ++rep) {
    for (TracePasses* c : configurations) {
      double cpu = 0, process_cpu = 0;
      const double wall = trace_image_once(c->scene, c->accel, c->threads, &c->timing.hits, &cpu, &process_cpu);
      c->timing.add(pixels(c->scene), wall, cpu);
      c->best_process_cpu_seconds = std::min(c->best_process_cpu_seconds, process_cpu);
    }
    if (between) between();
  }
}

#ifdef CGLAB_HAVE_EMBREE
// Embree's own sphere primitive (RTC_GEOMETRY_TYPE_SPHERE_POINT), one rtcIntersect1 per ray on
// one thread: the single-ray API, the like-for-like peer of our closest-hit query. Built once,
// traced per call, so that its passes can alternate with ours.
class EmbreePeer {
 public:
  explicit EmbreePeer(const Scene& scene)
      : scene_(scene), device_(rtcNewDevice(nullptr)), rtc_scene_(rtcNewScene(device_)) {
    if (!scene.spheres.empty()) {
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                            4 * sizeof(float), scene.spheres.size()));
      for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const Sphere& s = scene.spheres[i];
        v[4 * i + 0] = static_cast<float>(s.center.x);
        v[4 * i + 1] = static_cast<float>(s.center.y);
        v[4 * i + 2] = static_cast<float>(s.center.z);
        v[4 * i + 3] = static_cast<float>(s.radius);
      }
      attach(geometry);
    }
    if (!scene.triangles.empty()) {  // Embree's own triangle mesh (RTC_GEOMETRY_TYPE_TRIANGLE)
      const std::size_t n = scene.triangles.size();
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
      auto* index = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
          for (std::size_t a = 0; a < 3; ++a) v[9 * i + 3 * c + a] = static_cast<float>(scene.triangles[i].v[c][a]);
          index[3 * i + c] = static_cast<unsigned>(3 * i + c);
        }
      attach(geometry);
    }
    rtcCommitScene(rtc_scene_);
  }
  ~EmbreePeer() {
    rtcReleaseScene(rtc_scene_);
    rtcReleaseDevice(device_);
  }
  EmbreePeer(const EmbreePeer&) = delete;
  EmbreePeer& operator=(const EmbreePeer&) = delete;

  // One pass over the image (same tile order as ours, so both see the same ray coherence); with
  // `ids`, each pixel's hit written there (primitive + 1, 0: none), as a render writes its id.
  void trace_once(Timing& timing, std::uint32_t* ids = nullptr) const {
    const RayCamera camera(scene_.camera);
    const int w = scene_.camera.width, h = scene_.camera.height;
    std::uint64_t hits = 0;
    const double cpu0 = thread_cpu_seconds();
    const double s = seconds_of([&] {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      for (const Tile& tile : make_tiles(w, h, 32))
        for (int j = tile.y0; j < tile.y1; ++j)
          for (int i = tile.x0; i < tile.x1; ++i) {
            const Ray ray = camera.ray(i, j);
            RTCRayHit rh{};
            rh.ray.org_x = static_cast<float>(ray.origin.x);
            rh.ray.org_y = static_cast<float>(ray.origin.y);
            rh.ray.org_z = static_cast<float>(ray.origin.z);
            rh.ray.dir_x = static_cast<float>(ray.direction.x);
            rh.ray.dir_y = static_cast<float>(ray.direction.y);
            rh.ray.dir_z = static_cast<float>(ray.direction.z);
            rh.ray.tnear = 0;
            rh.ray.tfar = INFINITY;
            rh.ray.mask = UINT32_MAX;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(rtc_scene_, &context, &rh);
            const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            hits += hit;
            if (ids)
              ids[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] =
                  hit ? rh.hit.primID + 1 : 0;
          }
    });
    timing.add(static_cast<double>(w) * h, s, thread_cpu_seconds() - cpu0);
    timing.hits = hits;
  }

  // rtcIntersect8 over `rays` in packets of eight (rays.size() a multiple of 8), and rtcIntersect1
  // over the same rays, hits counted.
  void intersect8_once(const std::vector<Ray>& rays, Timing& timing) const {
    timed_pass(timing, [&](RTCIntersectContext& context) {
      std::uint64_t hits = 0;
      alignas(32) int valid[8];
      std::fill(valid, valid + 8, -1);
      for (std::size_t first = 0; first < rays.size(); first += 8) {
        RTCRayHit8 rh;
        for (std::size_t k = 0; k < 8; ++k) {
          set_ray(rays[first + k], k, rh.ray, INFINITY);
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect8(valid, rtc_scene_, &context, &rh);
        for (std::size_t k = 0; k < 8; ++k) hits += rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
      }
      return std::pair{rays.size(), hits};
    });
  }
  void intersect1_once(const std::vector<Ray>& rays, Timing& timing) const {
    timed_pass(timing, [&](RTCIntersectContext& context) {
      std::uint64_t hits = 0;
      for (const Ray& ray : rays) {
        RTCRayHit rh{};
        set_ray(ray, 0, rh.ray, INFINITY);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(rtc_scene_, &context, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
      return std::pair{rays.size(), hits};
    });
  }
  // rtcOccluded8 over packets of eight, lanes[p] of packet p valid, t in (kShadowTnear, 1): the
  // ray's origin in float may lie just inside the surface it leaves (ours is moved off it in
  // double), and a t_min of 10⁻⁵ keeps Embree from finding that surface again (3·10⁻⁴ on these
  // rays of about 30 units, a thirtieth of the smallest sphere radius at 10⁶). Counts the occluded.
  static constexpr float kShadowTnear = 1e-5f;
  void occluded8_once(const std::vector<Ray>& rays, const std::vector<int>& lanes, Timing& timing) const {
    timed_pass(timing, [&](RTCIntersectContext& context) {
      std::uint64_t blocked = 0, traced = 0;
      for (std::size_t p = 0; p < lanes.size(); ++p) {
        alignas(32) int valid[8];
        RTCRay8 ray;
        for (std::size_t k = 0; k < 8; ++k) {
          valid[k] = static_cast<int>(k) < lanes[p] ? -1 : 0;
          set_ray(rays[8 * p + k], k, ray, 1.0f);
          ray.tnear[k] = kShadowTnear;
        }
        rtcOccluded8(valid, rtc_scene_, &context, &ray);
        for (int k = 0; k < lanes[p]; ++k) blocked += ray.tfar[k] < 0;  // Embree marks an occluded ray tfar = −inf
        traced += static_cast<std::uint64_t>(lanes[p]);
      }
      return std::pair{static_cast<std::size_t>(traced), blocked};
    });
  }

 private:
  // One timed pass on the calling thread: trace(context) returns the rays it traced and its hits.
  template <typename Trace> void timed_pass(Timing& timing, Trace&& trace) const {
    std::pair<std::size_t, std::uint64_t> counts{0, 0};
    const double cpu0 = thread_cpu_seconds();
    const double s = seconds_of([&] {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      counts = trace(context);
    });
    timing.add(static_cast<double>(counts.first), s, thread_cpu_seconds() - cpu0);
    timing.hits = counts.second;
  }
  // Lane k of an RTCRay1/4/8 (k = 0 for RTCRay) set to `ray` in float, t in (0, tfar).
  template <typename R> static void set_ray(const Ray& ray, std::size_t k, R& r, float tfar) {
    auto lane = [k](auto& field) -> auto& {
      if constexpr (std::is_array_v<std::remove_reference_t<decltype(field)>>)
        return field[k];
      else
        return field;
    };
    lane(r.org_x) = static_cast<float>(ray.origin.x);
    lane(r.org_y) = static_cast<float>(ray.origin.y);
    lane(r.org_z) = static_cast<float>(ray.origin.z);
    lane(r.dir_x) = static_cast<float>(ray.direction.x);
    lane(r.dir_y) = static_cast<float>(ray.direction.y);
    lane(r.dir_z) = static_cast<float>(ray.direction.z);
    lane(r.tnear) = 0;
    lane(r.tfar) = tfar;
    lane(r.time) = 0;
    lane(r.mask) = UINT32_MAX;
    lane(r.flags) = 0;
    lane(r.id) = 0;
  }
  void attach(RTCGeometry geometry) {
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(rtc_scene_, geometry);
    rtcReleaseGeometry(geometry);
  }

  const Scene& scene_;
  RTCDevice device_;
  RTCScene rtc_scene_;
};

Timing time_embree(const Scene& scene) {
  const EmbreePeer peer(scene);
  Timing timing;
  for (int rep = 0; rep < 3; ++rep) peer.trace_once(timing);
  return timing;
}
#endif

// SPD's balls at `size`, written by spd/ and read back by the NFF parser, as `cglab spd balls
// --size N | cglab raytrace render` would.
Scene spd_balls(int size) {
  std::ostringstream text;
  spd::NffWriter writer(text);
  spd::write_balls(writer, size);
  TextInput input = TextInput::from_string("balls-" + std::to_string(size) + ".nff", text.str());
  return parse_nff(input);
}

// The spd-balls-N rows: best of 2 full SPD renders on one thread each.
void bench_spd_balls(const BenchOptions& options, std::vector<BenchResult>& results) {
  for (int size = 2; size <= 5; ++size) {
    if (!options.wants("spd-balls-" + std::to_string(size))) continue;
    Scene scene = spd_balls(size);
    if (options.quick) scene.camera.width = scene.camera.height = 64;
    const Accelerator accel(scene);
    RenderOptions render_options;
    render_options.spd = true;
    render_options.threads = 1;
    Timing timing;
    std::uint64_t rays = 0;
    for (int rep = 0; rep < 2; ++rep) {
      const double cpu0 = thread_cpu_seconds();
      const RenderResult r = render(scene, accel, render_options);
      rays = r.stats.total();
      timing.add(static_cast<double>(rays), r.trace_seconds, thread_cpu_seconds() - cpu0);
    }
    char note[256];
    std::snprintf(note, sizeof note, "%u objects (spheres and the floor), %llu rays per image; %s", scene.object_count,
                  static_cast<unsigned long long>(rays), timing.spread().c_str());
    BenchResult row{"spd-balls-" + std::to_string(size), 1, timing.best_rays_per_second, "rays/s", note};
    row.objects = scene.object_count;
    results.push_back(row);
  }
}

struct TraversalStats {
  double nodes = 0, primitives = 0;  // per ray
};

// Node visits and primitive tests per eye ray over the whole image (an untimed counting pass).
TraversalStats traversal_stats(const Scene& scene, const Accelerator& accel) {
  const RayCamera camera(scene.camera);
  TraversalCounts counts;
  for (int j = 0; j < scene.camera.height; ++j)
    for (int i = 0; i < scene.camera.width; ++i) accel.closest_counted(camera.ray(i, j), 0, INFINITY, &counts);
  const double n = pixels(scene);
  return {static_cast<double>(counts.nodes) / n, static_cast<double>(counts.primitives) / n};
}

double load_average() {
#ifdef __EMSCRIPTEN__
  return -1;  // the page cannot see the machine's load (tests/web records it beside the page)
#else
  double load[1] = {-1};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
#endif
}

// Our row of a comparison with `note`, and where Embree was measured (`embree` not null) the ratios
// appended to the note (`embree_extra` inside their parentheses) and Embree's row after ours.
void push_compared_rows(const std::string& name, const Timing& ours, const Timing* embree, std::string note,
                        const std::string& embree_extra, std::vector<BenchResult>& results) {
  if (embree) {
    char ratios[256];
    std::snprintf(ratios, sizeof ratios, "; ours/embree %.2f (CPU time %.2f; embree %.1f ns/ray, %llu hits%s)",
                  ours.best_rays_per_second / embree->best_rays_per_second,
                  embree->best_cpu_ns_per_ray / ours.best_cpu_ns_per_ray, 1e9 / embree->best_rays_per_second,
                  static_cast<unsigned long long>(embree->hits), embree_extra.c_str());
    note += ratios;
  }
  results.push_back({name, 1, ours.best_rays_per_second, "rays/s", note});
  if (embree) results.push_back({"peer-embree-" + name, 1, embree->best_rays_per_second, "rays/s", embree->spread()});
}

// One scene's primary rays on one thread, ours and, where Embree is built in, its rtcIntersect1
// passes alternating with ours (best of 3 each): our row with the per-ray breakdown and the ratio,
// then Embree's row.
void compare_with_embree(const std::string& name, const Scene& scene, std::vector<BenchResult>& results) {
  const Accelerator accel(scene);
  const double load_before = load_average();
  TracePasses passes(scene, accel);
#ifdef CGLAB_HAVE_EMBREE
  const EmbreePeer peer(scene);
  Timing embree;
  alternate_passes(3, {&passes}, [&] { peer.trace_once(embree); });
#else
  alternate_passes(3, {&passes});
#endif
  const Timing& ours = passes.timing;
  const TraversalStats visits = traversal_stats(scene, accel);
  char note[512];
  std::snprintf(
      note, sizeof note,
      "%.1f ns/ray, %.2f node visits, %.2f primitive tests per ray; %llu hits; %s; 1-min load %.2f before, %.2f after",
      1e9 / ours.best_rays_per_second, visits.nodes, visits.primitives, static_cast<unsigned long long>(ours.hits),
      ours.spread().c_str(), load_before, load_average());
#ifdef CGLAB_HAVE_EMBREE
  push_compared_rows(name, ours, &embree, note, "", results);
#else
  push_compared_rows(name, ours, nullptr, note, "", results);
#endif
}

// The dense clouds of 10³ … 10⁶ spheres (--quick: 256², up to 10⁵) whose rows PREFIX-1k-spheres …
// PREFIX-1m-spheres (or ALSO_PREFIX-…, rows measured with them) are wanted, each handed to
// `compare` with its row name.
void for_each_dense_cloud(const BenchOptions& options, const std::string& prefix,
                          const std::function<void(const std::string&, Scene)>& compare,
                          const std::string& also_prefix = "") {
  const int resolution = options.quick ? 256 : 1024;
  const int sizes[] = {1000, 10000, 100000, 1000000};
  const char* names[] = {"1k", "10k", "100k", "1m"};
  for (int k = 0; k < 4; ++k) {
    if (options.quick && sizes[k] > 100000) break;
    const std::string name = prefix + "-" + names[k] + "-spheres";
    const bool also = !also_prefix.empty() && options.wants(also_prefix + "-" + names[k] + "-spheres");
    if (options.wants(name) || also) compare(name, dense_cloud(sizes[k], resolution));
  }
}

// The render path on the dense clouds: render() as `raytrace render --threads 1 --stats --ids`
// runs it (eye rays, an ambient-only material's shading, the frame buffer with each pixel's id),
// its trace_seconds against Embree's rtcIntersect1 writing each pixel's hit id, passes
// alternating, best of 3; then the same render on 2 threads (wall and CPU time: on the shared
// machine the wall ratio shows the load as much as the scaling). The note counts the pixels whose
// id differs from Embree's (float against double arithmetic at grazing hits and ties).
void compare_render_with_embree(const std::string& name, Scene scene, std::vector<BenchResult>& results) {
  scene.materials[0].ka = {0.2, 0.5, 0.8};
  scene.ambient = {1, 1, 1};
  const Accelerator accel(scene);
  const double load_before = load_average();
  RenderOptions options;
  options.threads = 1;
  options.ids = true;
  options.pool = bench_context().pool;
  RenderOptions two_threads = options;
  two_threads.threads = 2;
  Timing ours, ours2;
  RenderResult last;
  const auto render_once = [&](const RenderOptions& o, Timing& timing) {
    last = render(scene, accel, o);
    timing.add(pixels(scene), last.trace_seconds, last.trace_cpu_seconds);
    timing.hits = last.stats.eye_hits;
  };
#ifdef CGLAB_HAVE_EMBREE
  const EmbreePeer peer(scene);
  Timing embree;
  std::vector<std::uint32_t> embree_ids(static_cast<std::size_t>(pixels(scene)));
#endif
  for (int rep = 0; rep < 3; ++rep) {
    render_once(options, ours);
#ifdef CGLAB_HAVE_EMBREE
    peer.trace_once(embree, embree_ids.data());
#endif
    render_once(two_threads, ours2);
  }
  char note[512];
  std::snprintf(note, sizeof note, "%.1f ns/ray (trace_seconds), %llu hits; %s; 1-min load %.2f before, %.2f after",
                1e9 / ours.best_rays_per_second, static_cast<unsigned long long>(ours.hits), ours.spread().c_str(),
                load_before, load_average());
#ifdef CGLAB_HAVE_EMBREE
  std::size_t differing = 0;
  for (std::size_t k = 0; k < embree_ids.size(); ++k) differing += last.frame.ids[k] != embree_ids[k];
  push_compared_rows(name, ours, &embree, note, "; ids differ at " + std::to_string(differing) + " pixels", results);
#else
  push_compared_rows(name, ours, nullptr, note, "", results);
#endif
  std::snprintf(note, sizeof note,
                "%.2fx of 1 thread in wall time (best %.1f ms vs %.1f ms); CPU time %.1f ms (1 thread: %.1f ms); "
                "1-min load %.2f",
                ours.best_wall_seconds / ours2.best_wall_seconds, 1e3 * ours2.best_wall_seconds,
                1e3 * ours.best_wall_seconds, 1e3 * ours2.best_cpu_seconds, 1e3 * ours.best_cpu_seconds,
                load_average());
  results.push_back({name, 2, ours2.best_rays_per_second, "rays/s", note});
}

// An SPD scene at its distributed size, written by spd/ and read back by the NFF parser.
Scene spd_scene(const spd::Generator& generator) {
  std::ostringstream text;
  spd::NffWriter writer(text);
  generator.write(writer, generator.default_size);
  TextInput input = TextInput::from_string(std::string(generator.name) + ".nff", text.str());
  return parse_nff(input);
}

// The rows spd-render-NAME for all seven SPD scenes at their distributed size: the whole render
// by SPD's testing procedure (`raytrace render --spd`: 513² corner rays, shadow, mirror and
// refracted rays to depth 5), every ray kind counted, on 1 thread and on 2 (passes alternating,
// best of 3; --quick: 64² pixels, best of 1). Rays per second of trace_seconds; the note gives the
// render's milliseconds, its rays by kind and, for 2 threads, wall and CPU time against 1 thread.
void bench_spd_renders(const BenchOptions& options, std::vector<BenchResult>& results) {
  for (const spd::Generator& generator : spd::generators()) {
    const std::string name = "spd-render-" + std::string(generator.name);
    if (!options.wants(name)) continue;
    Scene scene = spd_scene(generator);
    if (options.quick) scene.camera.width = scene.camera.height = 64;
    const Accelerator accel(scene);
    const double load_before = load_average();
    RenderOptions one;
    one.spd = true;
    one.threads = 1;
    one.ids = false;  // as `raytrace render --spd` without --ids
    one.pool = bench_context().pool;
    RenderOptions two = one;
    two.threads = 2;
    Timing timing1, timing2;
    RayStats stats;
    for (int rep = 0; rep < (options.quick ? 1 : 3); ++rep)
      for (auto [o, timing] : {std::pair{&one, &timing1}, std::pair{&two, &timing2}}) {
        const RenderResult r = render(scene, accel, *o);
        stats = r.stats;
        timing->add(static_cast<double>(stats.total()), r.trace_seconds, r.trace_cpu_seconds);
      }
    char note[512];
    std::snprintf(
        note, sizeof note,
        "%.1f ms; %u objects; %llu rays (%llu eye, %llu shadow, %llu reflected, %llu refracted); CPU %.1f ms; "
        "%s; 1-min load %.2f before",
        1e3 * timing1.best_wall_seconds, scene.object_count, static_cast<unsigned long long>(stats.total()),
        static_cast<unsigned long long>(stats.eye_rays), static_cast<unsigned long long>(stats.shadow_rays),
        static_cast<unsigned long long>(stats.reflect_rays), static_cast<unsigned long long>(stats.refract_rays),
        1e3 * timing1.best_cpu_seconds, timing1.spread().c_str(), load_before);
    BenchResult row{name, 1, timing1.best_rays_per_second, "rays/s", note};
    row.objects = scene.object_count;
    results.push_back(row);
    std::snprintf(
        note, sizeof note,
        "%.1f ms; %.2fx of 1 thread in wall time; CPU time %.1f ms (1 thread: %.1f ms); 1-min load %.2f after",
        1e3 * timing2.best_wall_seconds, timing1.best_wall_seconds / timing2.best_wall_seconds,
        1e3 * timing2.best_cpu_seconds, 1e3 * timing1.best_cpu_seconds, load_average());
    row = {name, 2, timing2.best_rays_per_second, "rays/s", note};
    row.objects = scene.object_count;
    results.push_back(row);
  }
}

// The SPD triangle scenes at their distributed size (teapot, gears, tetra, mount),
// generated in memory (spd/), their triangles only (the polygons triangulated as the renderer
// does; mount's spheres and the floors left out, so that Embree's triangle mesh holds the same
// geometry), primary rays through the scene's own view at 512² (--quick: 64²).
void bench_spd_triangles(const BenchOptions& options, std::vector<BenchResult>& results) {
  for (const char* name : {"teapot", "gears", "tetra", "mount"}) {
    if (!options.wants("spd-" + std::string(name) + "-triangles")) continue;
    Scene scene = spd_scene(*spd::find_generator(name));
    scene.spheres.clear();
    scene.planes.clear();
    scene.cones.clear();
    scene.camera.width = scene.camera.height = options.quick ? 64 : 512;
    compare_with_embree("spd-" + std::string(name) + "-triangles", scene, results);
  }
}

// The scene file the ray-tracing lab opens for `name` ("spheres.scene"): the lab's own scene finder
// (spd/scene_catalog.h) over the data paths of the lab's context, as the app hands it one.
std::string find_scene_file(const std::string& name) {
  const DataPaths& paths = bench_context().paths;
  for (const spd::SceneEntry& entry : spd::scene_catalog(paths.scene_dirs))
    if (entry.name == name && !entry.file.empty()) return entry.file.string();  // a shipped file, not a generator
  throw Error("bench raytrace: no " + name + " in the scene folders (see 'cglab paths')");
}

// The ray-tracing lab's first full-resolution pass after an orbit, rendered by the lab's own tile
// scheduler (raytrace/progressive_render.h: 16-pixel tiles center-out, one eye ray per pixel
// center in pass 0, shadows and mirror and refracted rays to depth 5, batches of two tiles per
// thread) on the context's pool, at 640×480 (the example scenes' 320×240 at the lab's scale
// 200 %) on 2 threads, the eye orbited 30° in azimuth and 10° in elevation; best of 5 (--quick:
// 160×120). Each scene's accelerator is built before the clock starts, as the lab keeps it across
// an orbit.
void bench_lab_first_pass(const BenchOptions& options, std::vector<BenchResult>& results) {
  const int threads = 2;
  for (const char* name : {"spheres", "mirrors", "glass"}) {
    if (!options.wants(std::string("lab-first-pass-") + name)) continue;
    Scene scene = load_scene(find_scene_file(std::string(name) + ".scene"));
    Camera& c = scene.camera;
    c.eye = orbit_eye(c.center, c.up, c.eye - c.center, 30.0,
                      10.0);  // the lab's orbit (core/math/orbit.h), as after a drag
    c.width = options.quick ? 160 : 640;
    c.height = options.quick ? 120 : 480;
    const Accelerator accel(scene);
    const Tracer tracer(scene, accel);
    const RayCamera camera(c);
    ProgressiveRender::Budget first_pass;  // as the lab's budget in a headless shot: pass 0, whole
    first_pass.passes = 1;
    first_pass.threads = threads;
    first_pass.pool = bench_context().pool;
    const double load_before = load_average();
    Timing timing;
    RayStats pass_stats;
    for (int rep = 0; rep < 5; ++rep) {
      ProgressiveRender render;
      render.restart(c.width, c.height);
      const double cpu0 = process_cpu_seconds();
      const double seconds = seconds_of([&] { pass_stats = render.advance(tracer, camera, first_pass); });
      timing.add(static_cast<double>(pass_stats.total()), seconds, process_cpu_seconds() - cpu0);
    }
    char note[384];
    std::snprintf(note, sizeof note,
                  "first pass %dx%d after an orbit (30, 10 degrees): %llu rays (%llu eye, %llu shadow, %llu reflected, "
                  "%llu refracted), %.1f Mrays/s, "
                  "CPU %.1f ms; target <= 50 ms wall; 1-min load %.2f before, %.2f after",
                  c.width, c.height, static_cast<unsigned long long>(pass_stats.total()),
                  static_cast<unsigned long long>(pass_stats.eye_rays),
                  static_cast<unsigned long long>(pass_stats.shadow_rays),
                  static_cast<unsigned long long>(pass_stats.reflect_rays),
                  static_cast<unsigned long long>(pass_stats.refract_rays), timing.best_rays_per_second / 1e6,
                  1e3 * timing.best_cpu_seconds, load_before, load_average());
    results.push_back({std::string("lab-first-pass-") + name, threads, 1e3 * timing.best_wall_seconds, "ms", note});
  }
}

// primary-10k-spheres on 1 and all threads, and Embree's on one.
void bench_primary_10k(const BenchOptions& options, std::vector<BenchResult>& results) {
  const int all = options.threads > 0 ? options.threads : hardware_threads();
  const int resolution = options.quick ? 256 : 1024;
  char note[512];
  // Repetitions alternate between the configurations compared (1 vs all threads, 1k vs 1M
  // spheres), so that a change in the shared machine's load hits both sides of a ratio alike.
  const Scene scene = sphere_cloud(10000, resolution);
  const Accelerator accel(scene);
  const double load_before = load_average();
  TracePasses one_thread(scene, accel, 1), all_threads(scene, accel, all);
  alternate_passes(5, {&one_thread, &all_threads});
  const double load_after = load_average();
  const Timing &one = one_thread.timing, &many = all_threads.timing;
  std::snprintf(note, sizeof note, "%s; %llu hits", one.spread().c_str(), static_cast<unsigned long long>(one.hits));
  results.push_back({"primary-10k-spheres", 1, one.best_rays_per_second, "rays/s", note});
  // The speed-up is the ratio of the best wall times of the same run; the CPU times tell a busy
  // machine (wall ratio low, CPU times equal) from poor scaling (CPU time grows with threads).
  std::snprintf(note, sizeof note,
                "%.2fx of 1 thread (best wall %.1f ms vs %.1f ms); CPU time %.1f ms on tiles, %.1f ms in the process "
                "(1 thread: %.1f ms); "
                "1-min load %.2f before, %.2f after; %s",
                one.best_wall_seconds / many.best_wall_seconds, 1e3 * many.best_wall_seconds,
                1e3 * one.best_wall_seconds, 1e3 * many.best_cpu_seconds, 1e3 * all_threads.best_process_cpu_seconds,
                1e3 * one.best_cpu_seconds, load_before, load_after, many.spread().c_str());
  results.push_back({"primary-10k-spheres", all, many.best_rays_per_second, "rays/s", note});
#ifdef CGLAB_HAVE_EMBREE
  const Timing embree = time_embree(scene);
  std::snprintf(note, sizeof note, "ours/embree %.2f (CPU time: %.2f); %s; %llu hits (ours %llu)",
                one.best_rays_per_second / embree.best_rays_per_second,
                embree.best_cpu_ns_per_ray / one.best_cpu_ns_per_ray, embree.spread().c_str(),
                static_cast<unsigned long long>(embree.hits), static_cast<unsigned long long>(one.hits));
  results.push_back({"peer-embree-primary-10k-spheres", 1, embree.best_rays_per_second, "rays/s", note});
#endif
}

// primary-1k-spheres against primary-1m-spheres (--quick: 100k), ours and Embree's.
void bench_primary_scaling(const BenchOptions& options, std::vector<BenchResult>& results) {
  const int resolution = options.quick ? 256 : 1024;
  char note[512];
  const int large = options.quick ? 100000 : 1000000;
  const Scene small_scene = sphere_cloud(1000, resolution), large_scene = sphere_cloud(large, resolution);
  const Accelerator small_accel(small_scene), large_accel(large_scene);
  TracePasses small_passes(small_scene, small_accel), large_passes(large_scene, large_accel);
  alternate_passes(3, {&small_passes, &large_passes});
  const Timing &small_timing = small_passes.timing, &large_timing = large_passes.timing;
  results.push_back({"primary-1k-spheres", 1, small_timing.best_rays_per_second, "rays/s", small_timing.spread()});
  std::snprintf(note, sizeof note, "time per ray %.2fx that of 1k spheres (CPU time: %.2fx); %s",
                small_timing.best_rays_per_second / large_timing.best_rays_per_second,
                large_timing.best_cpu_ns_per_ray / small_timing.best_cpu_ns_per_ray, large_timing.spread().c_str());
  results.push_back({options.quick ? "primary-100k-spheres" : "primary-1m-spheres", 1,
                     large_timing.best_rays_per_second, "rays/s", note});
#ifdef CGLAB_HAVE_EMBREE
  const Timing embree_small = time_embree(small_scene), embree_large = time_embree(large_scene);
  results.push_back(
      {"peer-embree-primary-1k-spheres", 1, embree_small.best_rays_per_second, "rays/s", embree_small.spread()});
  std::snprintf(note, sizeof note, "time per ray %.2fx that of 1k spheres (CPU time: %.2fx); %s",
                embree_small.best_rays_per_second / embree_large.best_rays_per_second,
                embree_large.best_cpu_ns_per_ray / embree_small.best_cpu_ns_per_ray, embree_large.spread().c_str());
  results.push_back({options.quick ? "peer-embree-primary-100k-spheres" : "peer-embree-primary-1m-spheres", 1,
                     embree_large.best_rays_per_second, "rays/s", note});
#endif
}

// The image's eye rays in packet order: 32-pixel tiles as the render takes them, in each the 4×2
// pixel blocks row by row, eight rays a block (the image's sides are multiples of 32 here).
std::vector<Ray> eye_rays_in_packets(const Scene& scene) {
  const RayCamera camera(scene.camera);
  std::vector<Ray> rays;
  for (const Tile& tile : make_tiles(scene.camera.width, scene.camera.height, 32))
    for (int y = tile.y0; y < tile.y1; y += 2)
      for (int x = tile.x0; x < tile.x1; x += 4)
        for (int j = y; j < y + 2; ++j)
          for (int i = x; i < x + 4; ++i) rays.push_back(camera.ray(i, j));
  return rays;
}

// The shadow rays of the eye packets' hits to a point light at (8, 12, 25) (above, right of and
// behind the eye: every hit point has the same direction signs to it), as the tracer casts them
// (from the hits whose facing normal faces the light, moved off the surface, t in (0, 1)): each
// eye packet's such hits, in its lane order, one packet (lanes[p] of its eight valid; the rest
// copies of a valid one).
struct ShadowPackets {
  std::vector<Ray> rays;
  std::vector<int> lanes;
};
ShadowPackets shadow_packets(const Accelerator& accel, const std::vector<Ray>& eye_rays) {
  const Vec3d light{8, 12, 25};
  ShadowPackets packets;
  std::vector<Hit> hits(eye_rays.size());
  accel.closest_packet(eye_rays.data(), static_cast<int>(eye_rays.size()), 0, INFINITY, hits.data());
  for (std::size_t first = 0; first < eye_rays.size(); first += 8) {
    int count = 0;
    for (std::size_t k = first; k < first + 8; ++k) {
      if (!hits[k].found()) continue;
      const SurfacePoint sp = accel.surface(eye_rays[k], hits[k]);
      const Vec3d n = dot(sp.geometric_normal, eye_rays[k].direction) > 0 ? -sp.geometric_normal : sp.geometric_normal;
      if (!(dot(n, light - sp.position) > 0)) continue;  // facing away: the tracer casts no shadow ray
      const Vec3d origin = offset_point(sp.position, n);
      packets.rays.push_back({origin, light - origin});
      ++count;
    }
    if (count == 0) continue;
    for (int k = count; k < 8; ++k) packets.rays.push_back(packets.rays[packets.rays.size() - 1]);
    packets.lanes.push_back(count);
  }
  return packets;
}

// Our closest_packet over the eye rays in packets of eight on one thread (the same rays as the peers'),
// hits counted.
void closest_packets_once(const Accelerator& accel, const std::vector<Ray>& rays, Timing& timing) {
  std::vector<Hit> hits(8);
  std::uint64_t count = 0;
  const double cpu0 = thread_cpu_seconds();
  const double s = seconds_of([&] {
    for (std::size_t first = 0; first < rays.size(); first += 8) {
      accel.closest_packet(rays.data() + first, 8, 0, INFINITY, hits.data());
      for (const Hit& h : hits) count += h.found();
    }
  });
  timing.add(static_cast<double>(rays.size()), s, thread_cpu_seconds() - cpu0);
  timing.hits = count;
}

void occluded_packets_once(const Accelerator& accel, const ShadowPackets& packets, Timing& timing) {
  bool blocked[8];
  std::uint64_t count = 0, traced = 0;
  const double cpu0 = thread_cpu_seconds();
  const double s = seconds_of([&] {
    for (std::size_t p = 0; p < packets.lanes.size(); ++p) {
      accel.occluded_packet(packets.rays.data() + 8 * p, packets.lanes[p], 0, 1, blocked);
      for (int k = 0; k < packets.lanes[p]; ++k) count += blocked[k];
      traced += static_cast<std::uint64_t>(packets.lanes[p]);
    }
  });
  timing.add(static_cast<double>(traced), s, thread_cpu_seconds() - cpu0);
  timing.hits = count;
}

// The rows packet-dense-N-spheres (eye rays of 4×2 pixel blocks as packets, Accelerator::
// closest_packet) against Embree's rtcIntersect8 on the same packets, with rtcIntersect1 on the
// same rays as a second ratio; and packet-shadow-dense-N-spheres (those packets' hits' shadow
// rays to a point light, occluded_packet) against rtcOccluded8. One thread, passes alternating,
// best of 3; the ratios by rays per second of wall time and, in parentheses, of CPU time.
void compare_packets_with_embree(const std::string& name, const Scene& scene, const BenchOptions& options,
                                 std::vector<BenchResult>& results) {
  const Accelerator accel(scene);
  const std::vector<Ray> eye_rays = eye_rays_in_packets(scene);
  const ShadowPackets shadows = shadow_packets(accel, eye_rays);
  const bool primary = options.wants(name), shadow = options.wants("packet-shadow-" + name.substr(7));
  const double load_before = load_average();
  Timing ours, ours_shadow;
#ifdef CGLAB_HAVE_EMBREE
  const EmbreePeer peer(scene);
  Timing embree8, embree1, embree_shadow;
#endif
  for (int rep = 0; rep < 3; ++rep) {
    if (primary) {
      closest_packets_once(accel, eye_rays, ours);
#ifdef CGLAB_HAVE_EMBREE
      peer.intersect8_once(eye_rays, embree8);
      peer.intersect1_once(eye_rays, embree1);
#endif
    }
    if (shadow) {
      occluded_packets_once(accel, shadows, ours_shadow);
#ifdef CGLAB_HAVE_EMBREE
      peer.occluded8_once(shadows.rays, shadows.lanes, embree_shadow);
#endif
    }
  }
#ifdef CGLAB_HAVE_EMBREE
  const auto ratio = [](const Timing& a, const Timing& b) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.2f (CPU time %.2f)", a.best_rays_per_second / b.best_rays_per_second,
                  b.best_cpu_ns_per_ray / a.best_cpu_ns_per_ray);
    return std::string(buf);
  };
#endif
  char note[768];
  if (primary) {
    std::snprintf(note, sizeof note, "%.1f ns/ray, %llu hits; %s; 1-min load %.2f before, %.2f after",
                  1e9 / ours.best_rays_per_second, static_cast<unsigned long long>(ours.hits), ours.spread().c_str(),
                  load_before, load_average());
    std::string text = note;
#ifdef CGLAB_HAVE_EMBREE
    std::snprintf(
        note, sizeof note,
        "; ours/embree rtcIntersect8 %s, ours/embree rtcIntersect1 %s (embree8 %.1f, embree1 %.1f CPU ns/ray; "
        "%llu / %llu hits)",
        ratio(ours, embree8).c_str(), ratio(ours, embree1).c_str(), embree8.best_cpu_ns_per_ray,
        embree1.best_cpu_ns_per_ray, static_cast<unsigned long long>(embree8.hits),
        static_cast<unsigned long long>(embree1.hits));
    text += note;
#endif
    results.push_back({name, 1, ours.best_rays_per_second, "rays/s", text});
#ifdef CGLAB_HAVE_EMBREE
    results.push_back({"peer-embree8-" + name, 1, embree8.best_rays_per_second, "rays/s", embree8.spread()});
#endif
  }
  if (shadow) {
    const std::string shadow_name = "packet-shadow-" + name.substr(7);
    std::snprintf(note, sizeof note, "%.1f ns/ray, %llu of %zu packets' rays occluded; %s; 1-min load %.2f",
                  1e9 / ours_shadow.best_rays_per_second, static_cast<unsigned long long>(ours_shadow.hits),
                  shadows.lanes.size(), ours_shadow.spread().c_str(), load_average());
    std::string text = note;
#ifdef CGLAB_HAVE_EMBREE
    std::snprintf(note, sizeof note, "; ours/embree rtcOccluded8 %s (embree %.1f CPU ns/ray, %llu occluded)",
                  ratio(ours_shadow, embree_shadow).c_str(), embree_shadow.best_cpu_ns_per_ray,
                  static_cast<unsigned long long>(embree_shadow.hits));
    text += note;
#endif
    results.push_back({shadow_name, 1, ours_shadow.best_rays_per_second, "rays/s", text});
#ifdef CGLAB_HAVE_EMBREE
    results.push_back(
        {"peer-embree8-" + shadow_name, 1, embree_shadow.best_rays_per_second, "rays/s", embree_shadow.spread()});
#endif
  }
}

}  // namespace

std::vector<BenchResult> bench_raytrace(const BenchOptions& options) {
  std::vector<BenchResult> results;  // --only: each group runs only if one of its rows is wanted
  // dense-1k … dense-1m-spheres, then render-dense-1k … render-dense-1m-spheres.
  for_each_dense_cloud(options, "dense",
                       [&](const std::string& name, const Scene& scene) { compare_with_embree(name, scene, results); });
  for_each_dense_cloud(options, "render-dense", [&](const std::string& name, Scene scene) {
    compare_render_with_embree(name, std::move(scene), results);
  });
  // packet-dense-1k … -1m-spheres with packet-shadow-dense-1k … -1m-spheres.
  for_each_dense_cloud(
      options, "packet-dense",
      [&](const std::string& name, const Scene& scene) { compare_packets_with_embree(name, scene, options, results); },
      "packet-shadow-dense");
  bench_spd_triangles(options, results);
  bench_lab_first_pass(options, results);
  if (options.wants("primary-10k-spheres")) bench_primary_10k(options, results);
  const std::string large_row = options.quick ? "primary-100k-spheres" : "primary-1m-spheres";
  if (options.wants("primary-1k-spheres") || options.wants(large_row)) bench_primary_scaling(options, results);
  bench_spd_balls(options, results);
  bench_spd_renders(options, results);
  return results;
}

}  // namespace cglab
