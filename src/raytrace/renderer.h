// Rendering a whole image or one tile of it: eye rays per pixel (--spp N stratified samples, or
// SPD's corner rays), Whitted tracing (tracer.h), and tiles spread over the program's thread
// pool (core/thread_pool.h, kept for the program's run). The window lab renders tile by tile, the command line all at
// once.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/thread_pool.h"
#include "raytrace/camera.h"
#include "raytrace/tracer.h"

namespace cglab::raytrace {

// What rendering costs per pixel at most, for the memory budget (core/memory_budget.h): a Frame's
// 48 bytes (all channels), the RGB8 picture made of it and the PNG being encoded.
constexpr std::uint64_t kRenderBytesPerPixel = 64;

// Which records of each pixel's first eye ray a Frame keeps besides its colour. The lab's views
// show all three; a command-line render needs the ids for --ids alone, and a channel not kept is
// neither allocated nor written (an eye ray of an ambient material costs little more than the
// traversal, so each per-pixel store counts).
struct FrameChannels {
  bool ids = true, normals = true, depth = true;
};

// Per-pixel accumulation, row 0 at the bottom (pixel (i, j) is index j·width + i). The colour sum
// stays in double: the picture is the sum's mean rounded once, as docs/reference.md gives it.
struct Frame {
  int width = 0, height = 0;
  std::vector<Vec3d> color_sum;
  std::vector<std::uint32_t> samples;
  std::vector<std::uint32_t> ids;  // object seen by the pixel's first eye ray (0: none); empty: not kept
  std::vector<Vec3f> normals;      // its facing unit normal; empty: not kept
  std::vector<float> depth;        // its distance from the eye (inf: none); empty: not kept
  Frame() = default;
  Frame(int w, int h, FrameChannels channels = {});
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  }
  // Mean of the samples so far (unclamped).
  Vec3d color(int i, int j) const;
};

struct Tile {
  int x0, y0, x1, y1;  // pixels [x0, x1) × [y0, y1)
};
std::vector<Tile> make_tiles(int width, int height, int size = 16);

// The sub-pixel offset in [−0.5, 0.5)² of sample k of n for a pixel: the center for n = 1, a
// jittered √n × √n grid when n is a square, else a jittered Latin hypercube (one sample per row
// and per column stratum). `seed` varies the jitter between pixels and passes.
Vec2d sample_offset(std::uint64_t seed, int k, int n);

// The jitter seed of the pixel at `pixel_index` (Frame::index) in progressive pass `pass`.
std::uint64_t pixel_seed(std::size_t pixel_index, int pass);
// The sub-pixel offset of eye ray k of `spp` for a pixel in pass `pass` (seed: pixel_seed): the
// center for one sample in pass 0, else sample_offset's pattern. What render_tile casts.
Vec2d pixel_sample_offset(std::uint64_t seed, int pass, int k, int spp);

// Adds `spp` samples (pass `pass` of a progressive refinement: varying the jitter) to every pixel
// of the tile; pass 0 stores them (the frame is empty then). Pass 0 also records the channels the
// frame keeps (ids, normals, depth) of the first sample.
void render_tile(const Tracer& tracer, const RayCamera& camera, const Tile& tile, int spp, int pass, Frame& frame,
                 RayStats& stats);

// Runs fn(tile_index, worker) for every tile on `threads` threads of `pool` — the caller and the
// pool's workers, kept between calls (ThreadPool::for_each; the pool is grown to `threads`) —
// tiles handed out through an atomic counter (one atomic operation per tile), in tile order;
// worker is in [0, threads). Calls progress(done, total) from the calling thread about 10 times a
// second. Calls are serialized; one made from inside fn runs on its thread alone.
void for_each_tile(ThreadPool& pool, int tile_count, int threads, const std::function<void(int, int)>& fn,
                   const std::function<void(int, int)>& progress = {});

struct RenderOptions {
  int threads = 0;  // 0: all cores
  int spp = 1;
  bool spd = false;  // SPD testing procedure: (W+1)×(H+1) corner rays, 2×2 averaged into W×H
  int max_depth = 5;
  bool ids = true;  // keep each pixel's object id (Frame::ids, for --ids); normals and depth are the lab's alone
  // The pool the tiles run on; null: the program's pool, shared_thread_pool() (core/thread_pool.h).
  ThreadPool* pool = nullptr;
};

struct RenderResult {
  Frame frame;  // W × H pixels (after SPD averaging)
  RayStats stats;
  double trace_seconds = 0;
  double trace_cpu_seconds = 0;  // the process's CPU time over the same span (all render threads)
  int threads = 1;
};

int resolve_threads(int requested);

// `progress(done, total)` (tiles) is called by the calling thread after each tile it rendered
// itself: the caller works as every worker does, so reporting costs no thread.
RenderResult render(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                    const std::function<void(int, int)>& progress = {});

// round(255·clamp(c, 0, 1)) per channel: the contract's one clamp, at the end, no gamma.
std::uint8_t to_byte(double c);

}  // namespace cglab::raytrace
