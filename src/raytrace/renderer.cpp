// Image rendering (see renderer.h).
#include "raytrace/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>

#include "core/thread_pool.h"
#include "raytrace/ray_packet.h"

namespace cglab::raytrace {

Frame::Frame(int w, int h, FrameChannels channels) : width(w), height(h) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  color_sum.assign(n, Vec3d{});
  samples.assign(n, 0);
  if (channels.ids) ids.assign(n, 0);
  if (channels.normals) normals.assign(n, Vec3f{});
  if (channels.depth) depth.assign(n, INFINITY);
}

Vec3d Frame::color(int i, int j) const {
  const std::size_t k = index(i, j);
  return samples[k] ? color_sum[k] / static_cast<double>(samples[k]) : Vec3d{};
}

std::vector<Tile> make_tiles(int width, int height, int size) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size)
      tiles.push_back({x, y, std::min(width, x + size), std::min(height, y + size)});
  return tiles;
}

namespace {

// CPU time of the whole process (every render thread), for RenderResult::trace_cpu_seconds.
double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1p-53; }

}  // namespace

Vec2d sample_offset(std::uint64_t seed, int k, int n) {
  if (n <= 1) return {0, 0};
  const std::uint64_t h = mix(seed * 0x100000001B3ull + static_cast<std::uint64_t>(k));
  const double jx = unit(mix(h)), jy = unit(mix(h ^ 0x5555));
  const int g = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  if (g * g == n) return {((k % g) + jx) / g - 0.5, ((k / g) + jy) / g - 0.5};
  // Latin hypercube: column stratum k, row stratum π(k) for a per-pixel pseudo-random permutation
  // (an affine map k → (a·k + b) mod n with a coprime to n).
  std::uint64_t a = mix(seed ^ 0xA5A5) % static_cast<std::uint64_t>(n);
  auto gcd = [](std::uint64_t x, std::uint64_t y) {
    while (y) x %= y, std::swap(x, y);
    return x;
  };
  while (a == 0 || gcd(a, static_cast<std::uint64_t>(n)) != 1) a = (a + 1) % static_cast<std::uint64_t>(n);
  const std::uint64_t b = mix(seed ^ 0x3C3C) % static_cast<std::uint64_t>(n);
  const auto row = static_cast<int>((a * static_cast<std::uint64_t>(k) + b) % static_cast<std::uint64_t>(n));
  return {(k + jx) / n - 0.5, (row + jy) / n - 0.5};
}

std::uint64_t pixel_seed(std::size_t pixel_index, int pass) {
  return mix((static_cast<std::uint64_t>(pass) << 40) ^ pixel_index);
}

Vec2d pixel_sample_offset(std::uint64_t seed, int pass, int k, int spp) {
  return pass == 0 && spp == 1 ? Vec2d{0, 0} : sample_offset(seed, k, spp);
}

void render_tile(const Tracer& tracer, const RayCamera& camera, const Tile& tile, int spp, int pass, Frame& frame,
                 RayStats& stats) {
  // Counted locally and added once: the callers' per-worker RayStats may share a cache line.
  RayStats local;
  // Set up once per tile: whether the pixel centers alone are cast (no jitter seed needed), and
  // which of the first eye ray's records the frame keeps.
  const bool centered = pass == 0 && spp == 1;
  const bool keep_ids = pass == 0 && !frame.ids.empty(), keep_normals = pass == 0 && !frame.normals.empty(),
             keep_depth = pass == 0 && !frame.depth.empty();
  const bool wants_info = keep_ids || keep_normals || keep_depth;
  PrimaryInfo asked;  // what the tracer records of the first eye ray
  asked.geometry = keep_normals || keep_depth;
  if (centered && tracer.packets_pay()) {
    // Pass 0's one centered sample (the lab's first pass and the command line's default) where
    // the scene is large enough for packets: the eye rays of each 4×2 pixel block (fewer at the
    // tile's edges) traced as one packet (Tracer::trace_eye_packet), and a store in place of the
    // sums (the frame is empty in pass 0).
    for (int y = tile.y0; y < tile.y1; y += 2)
      for (int x = tile.x0; x < tile.x1; x += 4) {
        Ray rays[kPacketRays];
        std::size_t pixels[kPacketRays];
        int count = 0;
        for (int j = y; j < std::min(y + 2, tile.y1); ++j)
          for (int i = x; i < std::min(x + 4, tile.x1); ++i) {
            pixels[count] = frame.index(i, j);
            rays[count++] = camera.ray(i, j);
          }
        PrimaryInfo infos[kPacketRays];
        Vec3d colors[kPacketRays];
        for (int k = 0; k < count; ++k) infos[k] = asked;
        tracer.trace_eye_packet(rays, count, local, wants_info ? infos : nullptr, colors);
        for (int k = 0; k < count; ++k) {
          const std::size_t px = pixels[k];
          if (keep_ids) frame.ids[px] = infos[k].object;
          if (keep_normals) frame.normals[px] = Vec3f(infos[k].normal);
          if (keep_depth) frame.depth[px] = static_cast<float>(infos[k].distance);
          frame.color_sum[px] = colors[k];
          frame.samples[px] = 1;
        }
      }
    stats += local;
    return;
  }
  for (int j = tile.y0; j < tile.y1; ++j) {
    for (int i = tile.x0; i < tile.x1; ++i) {
      const std::size_t px = frame.index(i, j);
      Vec3d sum{};
      if (centered) {
        // The same one centered sample ray by ray (a scene too small for packets).
        PrimaryInfo info = asked;
        sum = tracer.trace_eye(camera.ray(i, j), local, wants_info ? &info : nullptr);
        if (keep_ids) frame.ids[px] = info.object;
        if (keep_normals) frame.normals[px] = Vec3f(info.normal);
        if (keep_depth) frame.depth[px] = static_cast<float>(info.distance);
        frame.color_sum[px] = sum;
        frame.samples[px] = 1;
        continue;
      }
      const std::uint64_t seed = pixel_seed(px, pass);
      for (int k = 0; k < spp; ++k) {
        // pixel_sample_offset's rule, written out: calling it here (even inlined) changes how
        // GCC 12 allocates this loop's registers, about 40 instructions more per pixel.
        const Vec2d o = sample_offset(seed, k, spp);
        PrimaryInfo info = asked;
        const bool first = wants_info && k == 0;
        sum += tracer.trace_eye(camera.ray(i + o.x, j + o.y), local, first ? &info : nullptr);
        if (first) {
          if (keep_ids) frame.ids[px] = info.object;
          if (keep_normals) frame.normals[px] = Vec3f(info.normal);
          if (keep_depth) frame.depth[px] = static_cast<float>(info.distance);
        }
      }
      frame.color_sum[px] += sum;
      frame.samples[px] += static_cast<std::uint32_t>(spp);
    }
  }
  stats += local;
}

// The caller's pool, grown to the most threads any render asked for and kept by its owner (the
// lab renders a batch of tiles every frame, on the pool its LabContext lent it).
void for_each_tile(ThreadPool& pool, int tile_count, int threads, const std::function<void(int, int)>& fn,
                   const std::function<void(int, int)>& progress) {
  if (tile_count <= 0) return;
  threads = std::max(1, threads);
  pool.grow(threads);
  pool.for_each(tile_count, fn, progress, threads);
}

int resolve_threads(int requested) { return requested > 0 ? requested : hardware_threads(); }

std::uint8_t to_byte(double c) { return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); }

RenderResult render(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                    const std::function<void(int, int)>& progress) {
  RenderResult result;
  result.threads = resolve_threads(options.threads);
  const int w = scene.camera.width, h = scene.camera.height;
  // SPD: the frustum is sampled at the (W+1)×(H+1) pixel corners, one ray each.
  const int gw = options.spd ? w + 1 : w, gh = options.spd ? h + 1 : h;
  const int spp = options.spd ? 1 : std::max(1, options.spp);
  const RayCamera camera(scene.camera, gw, gh);
  const Tracer tracer(scene, accel, options.max_depth, options.spd);
  const FrameChannels channels{options.ids, false, false};
  Frame grid(gw, gh, channels);
  // 32-pixel tiles: a quarter of the hand-outs of 16-pixel ones, and as many tiles per thread as
  // balance needs (1024 at 1024²); measured at 10⁶ dense spheres about 1.5 % less CPU time per ray
  // (10⁴: within the noise). The picture does not depend on the tiling.
  const auto tiles = make_tiles(gw, gh, 32);
  std::vector<RayStats> per_worker(static_cast<std::size_t>(result.threads));
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  const int tile_count = static_cast<int>(tiles.size());
  std::atomic<int> tiles_done{0};
  for_each_tile(options.pool != nullptr ? *options.pool : shared_thread_pool(), tile_count, result.threads,
                [&](int t, int worker) {
                  render_tile(tracer, camera, tiles[static_cast<std::size_t>(t)], spp, 0, grid,
                              per_worker[static_cast<std::size_t>(worker)]);
                  const int done = ++tiles_done;
                  if (progress && worker == 0) progress(done, tile_count);  // worker 0 is the calling thread
                },
                {});
  result.trace_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.trace_cpu_seconds = process_cpu_seconds() - cpu_start;
  for (const auto& s : per_worker) result.stats += s;
  if (!options.spd) {
    result.frame = std::move(grid);
    return result;
  }
  // Each pixel averages its four corners; its id comes from its lower-left corner.
  Frame frame(w, h, channels);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t px = frame.index(i, j), c = grid.index(i, j);
      frame.color_sum[px] = grid.color(i, j) + grid.color(i + 1, j) + grid.color(i, j + 1) + grid.color(i + 1, j + 1);
      frame.samples[px] = 4;
      if (options.ids) frame.ids[px] = grid.ids[c];
    }
  result.frame = std::move(frame);
  return result;
}

}  // namespace cglab::raytrace
