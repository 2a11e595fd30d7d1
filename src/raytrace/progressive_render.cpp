// See progressive_render.h: passes of center-out tiles within a time budget, on for_each_tile's
// threads (renderer.h), each tile through render_tile — the one eye-ray and sample code.
#include "raytrace/progressive_render.h"

#include <algorithm>
#include <cmath>

namespace cglab::raytrace {

void ProgressiveRender::restart(int width, int height) {
  frame_ = Frame(width, height);
  tiles_ = make_tiles(width, height, kTileSize);
  const double cx = width / 2.0, cy = height / 2.0;
  const auto distance = [cx, cy](const Tile& t) {
    return std::hypot((t.x0 + t.x1) / 2.0 - cx, (t.y0 + t.y1) / 2.0 - cy);
  };
  std::stable_sort(tiles_.begin(), tiles_.end(),
                   [&](const Tile& a, const Tile& b) { return distance(a) < distance(b); });
  pass_ = 0;
  next_tile_ = 0;
  done_ = tiles_.empty();
}

RayStats ProgressiveRender::advance(const Tracer& tracer, const RayCamera& camera, const Budget& budget) {
  RayStats total;
  if (done_) return total;
  // Without a pool the tiles run on the calling thread alone (a pool of one thread starts none).
  ThreadPool calling_thread_only(1);
  ThreadPool& pool = budget.pool != nullptr ? *budget.pool : calling_thread_only;
  const int threads = budget.pool != nullptr ? std::max(1, budget.threads) : 1;
  const bool timed = budget.seconds > 0 && budget.clock;
  const double start = timed ? budget.clock() : 0.0;
  const int pass_at_start = pass_;
  for (;;) {
    // Timed: batches of 2 tiles per thread, so that the call stops soon after its budget. Untimed
    // (the rest of the current pass): one hand-out of all of its tiles, each batch being a wake-up
    // of the pool's threads (600 of them for a 640×480 pass on 2 threads otherwise); the tiles
    // still go out center-first through the pool's counter.
    const std::size_t left = tiles_.size() - next_tile_;
    const std::size_t batch = timed ? std::min(left, static_cast<std::size_t>(threads) * 2) : left;
    const int spp = pass_ == 0 ? 1 : kRefinementSamples;
    std::vector<RayStats> stats(static_cast<std::size_t>(threads));
    for_each_tile(pool, static_cast<int>(batch), threads, [&](int t, int worker) {
      render_tile(tracer, camera, tiles_[next_tile_ + static_cast<std::size_t>(t)], spp, pass_, frame_,
                  stats[static_cast<std::size_t>(worker)]);
    });
    for (const RayStats& s : stats) total += s;
    next_tile_ += batch;
    if (next_tile_ == tiles_.size()) {
      next_tile_ = 0;
      if (++pass_ >= std::max(1, budget.passes)) {
        done_ = true;
        return total;
      }
    }
    if (timed ? budget.clock() - start >= budget.seconds : pass_ != pass_at_start) return total;
  }
}

}  // namespace cglab::raytrace
