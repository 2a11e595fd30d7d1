// Progressive rendering for an interactive view (Assignment 4 in a window): the
// image is refined in passes — pass 0 casts one ray through every pixel center (the picture of
// `raytrace render --spp 1`), each further pass adds 4 stratified samples — tile by tile, tiles
// nearest the image center first, within a time budget per call, so a window shows tiles as they
// finish and keeps refining while idle. The result never depends on the budget, the clock or the
// thread count: only on how many passes were completed.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "raytrace/camera.h"
#include "raytrace/renderer.h"
#include "raytrace/tracer.h"

namespace cglab::raytrace {

class ProgressiveRender {
 public:
  static constexpr int kTileSize = 16;
  static constexpr int kRefinementSamples = 4;  // per pixel in every pass after the first

  // Starts over with an empty width × height frame at pass 0.
  void restart(int width, int height);

  struct Budget {
    int passes = 1;                 // the passes the image gets in all (at least 1)
    int threads = 1;                // render threads (resolved: at least 1)
    ThreadPool* pool = nullptr;     // the pool they run on (the lab's LabContext::pool); null: the caller alone
    double seconds = 0;             // > 0: stop after the batch that used it up; 0: after the pass that was current
    std::function<double()> clock;  // seconds on a monotonic clock (used only when seconds > 0)
  };
  // Renders batches of tiles (2 per thread; without a time budget, the rest of the pass at once)
  // until the budget is spent or the image is done.
  // Returns the rays cast by this call.
  RayStats advance(const Tracer& tracer, const RayCamera& camera, const Budget& budget);

  const Frame& frame() const { return frame_; }
  int pass() const { return pass_; }  // the pass being rendered (== passes once done)
  bool done() const { return done_; }
  // The tiles in the order they are rendered: center-out (what the eye looks at appears first).
  const std::vector<Tile>& tiles() const { return tiles_; }
  std::size_t next_tile() const { return next_tile_; }

 private:
  Frame frame_;
  std::vector<Tile> tiles_;
  int pass_ = 0;
  std::size_t next_tile_ = 0;
  bool done_ = true;  // nothing to render before restart()
};

}  // namespace cglab::raytrace
