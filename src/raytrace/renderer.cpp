// Image rendering (see renderer.h).
#include "raytrace/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace cglab::raytrace {

Frame::Frame(int w, int h) : width(w), height(h) {
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  color_sum.assign(n, Vec3d{});
  samples.assign(n, 0);
  ids.assign(n, 0);
  normals.assign(n, Vec3f{});
  depth.assign(n, INFINITY);
}

Vec3d Frame::color(int i, int j) const {
  const std::size_t k = index(i, j);
  return samples[k] ? color_sum[k] / static_cast<double>(samples[k]) : Vec3d{};
}

std::vector<Tile> make_tiles(int width, int height, int size) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size) tiles.push_back({x, y, std::min(width, x + size), std::min(height, y + size)});
  return tiles;
}

namespace {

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

std::uint64_t pixel_seed(std::size_t pixel_index, int pass) { return mix((static_cast<std::uint64_t>(pass) << 40) ^ pixel_index); }

Vec2d pixel_sample_offset(std::uint64_t seed, int pass, int k, int spp) {
  return pass == 0 && spp == 1 ? Vec2d{0, 0} : sample_offset(seed, k, spp);
}

void render_tile(const Tracer& tracer, const RayCamera& camera, const Tile& tile, int spp, int pass, Frame& frame, RayStats& stats) {
  // Counted locally and added once: the callers' per-worker RayStats may share a cache line.
  RayStats local;
  for (int j = tile.y0; j < tile.y1; ++j) {
    for (int i = tile.x0; i < tile.x1; ++i) {
      const std::size_t px = frame.index(i, j);
      const std::uint64_t seed = pixel_seed(px, pass);
      Vec3d sum{};
      for (int k = 0; k < spp; ++k) {
        // pixel_sample_offset's rule, written out: calling it here (even inlined) changes how
        // GCC 12 allocates this loop's registers, about 40 instructions more per pixel.
        const Vec2d o = pass == 0 && spp == 1 ? Vec2d{0, 0} : sample_offset(seed, k, spp);
        PrimaryInfo info;
        const bool first = pass == 0 && k == 0;
        sum += tracer.trace_eye(camera.ray(i + o.x, j + o.y), local, first ? &info : nullptr);
        if (first) {
          frame.ids[px] = info.object;
          frame.normals[px] = Vec3f(info.normal);
          frame.depth[px] = static_cast<float>(info.distance);
        }
      }
      frame.color_sum[px] += sum;
      frame.samples[px] += static_cast<std::uint32_t>(spp);
    }
  }
  stats += local;
}

namespace {

// Worker threads kept for the whole run of the program: a render (or the lab's batch of tiles
// each frame) wakes them instead of starting threads. One job at a time; workers take tiles
// from the job's counter (one atomic operation per tile, none per ray).
class TilePool {
 public:
  static TilePool& instance() {
    static TilePool pool;
    return pool;
  }

  void run(int tile_count, int threads, const std::function<void(int, int)>& fn, const std::function<void(int, int)>& progress) {
    // A job started from inside a job's tile runs on the calling worker alone.
    if (inside_job_) return run_serially(tile_count, fn, progress);
    std::lock_guard job_lock(job_mutex_);
    const int helpers = std::max(0, threads - 1);
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(workers_.size()) < helpers) {
        const int id = static_cast<int>(workers_.size()) + 1;
        workers_.emplace_back([this, id] { work(id); });
      }
      fn_ = &fn;
      tile_count_ = tile_count;
      next_.store(0);
      done_.store(0);
      helpers_ = helpers;
      running_ = helpers;
      ++generation_;
    }
    wake_.notify_all();
    if (!progress) {
      take_tiles(0);
    } else if (helpers == 0) {
      run_serially(tile_count, fn, progress);
    } else {
      // The calling thread reports progress instead of taking tiles when there are helpers.
      // The last report is always (total, total).
      std::unique_lock lock(mutex_);
      for (int done = 0; done < tile_count;) {
        finished_.wait_for(lock, std::chrono::milliseconds(100), [&] { return done_.load() >= tile_count; });
        done = done_.load();
        lock.unlock();
        try {
          progress(done, tile_count);
        } catch (...) {
          lock.lock();
          fail(std::current_exception());
          break;
        }
        lock.lock();
      }
    }
    std::unique_lock lock(mutex_);
    finished_.wait(lock, [&] { return running_ == 0; });  // every helper is back: fn may go
    fn_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

  ~TilePool() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
  }

 private:
  struct InsideJob {  // marks the thread as running a tile for as long as it lives
    bool outer = inside_job_;
    InsideJob() { inside_job_ = true; }
    ~InsideJob() { inside_job_ = outer; }
  };

  void run_serially(int tile_count, const std::function<void(int, int)>& fn, const std::function<void(int, int)>& progress) {
    const InsideJob inside;
    for (int t = 0; t < tile_count; ++t) {
      fn(t, 0);
      if (progress) progress(t + 1, tile_count);
    }
  }

  void fail(std::exception_ptr error) {  // called with mutex_ held
    if (!error_) error_ = std::move(error);
    next_.store(tile_count_);
    done_.store(tile_count_);
    finished_.notify_all();
  }

  // A tile that throws ends the handing out of tiles; run() rethrows once every helper is back.
  void take_tiles(int worker) {
    const InsideJob inside;
    for (int t; (t = next_.fetch_add(1, std::memory_order_relaxed)) < tile_count_;) {
      try {
        (*fn_)(t, worker);
      } catch (...) {
        std::lock_guard lock(mutex_);
        fail(std::current_exception());
        break;
      }
      if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == tile_count_) {
        std::lock_guard lock(mutex_);
        finished_.notify_all();
      }
    }
  }

  void work(int id) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
        if (stop_) return;
        seen = generation_;
        if (id > helpers_) continue;  // this job asked for fewer threads
      }
      take_tiles(id);
      std::lock_guard lock(mutex_);
      if (--running_ == 0) finished_.notify_all();
    }
  }

  std::mutex job_mutex_;  // one job at a time
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::vector<std::thread> workers_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int tile_count_ = 0, helpers_ = 0, running_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  alignas(64) std::atomic<int> next_{0};
  alignas(64) std::atomic<int> done_{0};
  static thread_local bool inside_job_;
};

thread_local bool TilePool::inside_job_ = false;

}  // namespace

void for_each_tile(int tile_count, int threads, const std::function<void(int, int)>& fn, const std::function<void(int, int)>& progress) {
  if (tile_count <= 0) return;
  TilePool::instance().run(tile_count, std::max(1, threads), fn, progress);
}

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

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
  Frame grid(gw, gh);
  const auto tiles = make_tiles(gw, gh);
  std::vector<RayStats> per_worker(static_cast<std::size_t>(result.threads));
  const auto start = std::chrono::steady_clock::now();
  for_each_tile(
      static_cast<int>(tiles.size()), result.threads,
      [&](int t, int worker) { render_tile(tracer, camera, tiles[static_cast<std::size_t>(t)], spp, 0, grid, per_worker[static_cast<std::size_t>(worker)]); },
      progress);
  result.trace_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& s : per_worker) result.stats += s;
  if (!options.spd) {
    result.frame = std::move(grid);
    return result;
  }
  // Each pixel averages its four corners; ids, normals and depth come from its lower-left corner.
  Frame frame(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t px = frame.index(i, j), c = grid.index(i, j);
      frame.color_sum[px] = grid.color(i, j) + grid.color(i + 1, j) + grid.color(i, j + 1) + grid.color(i + 1, j + 1);
      frame.samples[px] = 4;
      frame.ids[px] = grid.ids[c];
      frame.normals[px] = grid.normals[c];
      frame.depth[px] = grid.depth[c];
    }
  result.frame = std::move(frame);
  return result;
}

}  // namespace cglab::raytrace
