// `cglab bench flight`: the flight lab's frame time on the current GL driver (Mesa llvmpipe in CI
// and on the course machines). Workload: the default scene at 1280×720 — two helicopters with
// lighting, both textures and stencilled planar shadows, rotors animating — rendered into the
// headless EGL pbuffer; each frame ends with glFinish, so the time is what a window would wait
// for. 20 warm-up frames, then 200 timed (40 with --quick). Target: ≥ 60 frames/s.
#include <chrono>
#include <ctime>

#include "app/lab_host.h"
#include "app/lab_session.h"
#include "bench/bench.h"
#include "gl/gl.h"
#include "gl/headless_context.h"

namespace cglab {

std::vector<BenchResult> bench_flight(const BenchOptions& options) {
  constexpr int kWidth = 1280, kHeight = 720, kWarmUp = 20;
  const int frames = options.quick ? 40 : 200;
  gl::HeadlessContext surface(kWidth, kHeight);
  LabHost host("flight", false);
  const auto frame = [&host] {
    host.step(1.0 / 60.0, dock_layout(kWidth, kHeight, false));
    glFinish();
  };
  for (int i = 0; i < kWarmUp; ++i) frame();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int i = 0; i < frames; ++i) frame();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Process CPU time, all threads (llvmpipe rasterises on worker threads): on a shared, loaded
  // machine this says more about the frame's cost than the wall clock does.
  const double cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double fps = frames / seconds;
  return {{"frames-1280x720", 1, fps, "frames/s",
           std::to_string(1000.0 / fps) + " ms/frame on " + gl::renderer_description()},
          {"cpu-per-frame-1280x720", 1, 1000.0 * cpu_seconds / frames, "ms", "CPU time of all threads per frame"}};
}

}  // namespace cglab
