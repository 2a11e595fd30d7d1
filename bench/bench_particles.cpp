// `cglab bench particles` (docs/reference.md, "Benchmarks"): the particle update against the
// machine's memory bandwidth, measured in the same run.
//   update-1m-4-obstacles  1,000,000 particles of the default scene (its 4 obstacles, seed 1),
//                          particle-steps/s, best of 3 runs of 10 steps, threads 1 and all;
//   triad-bandwidth        STREAM triad a[i] = b[i] + s·c[i] over 3 × 16 Mi doubles (384 MiB),
//                          bytes/s counted as STREAM does (24 bytes per element), best of 5,
//                          threads 1 and all;
//   bytes-per-particle-step the bytes one particle-step must read and write (112), so that
//                          bandwidth / bytes is the bound the update is compared with (the note;
//                          also against the triad's real traffic, 32 bytes per element with the
//                          write-allocate of its stores, which the update does not pay).
//   lab-frame-100k-MODE    the particles lab's whole frame (update with its step, draw, glFinish)
//                          at 100,000 particles, 1280×720, headless EGL on the current driver (Mesa
//                          llvmpipe here), MODE = lines (the default), points, billboards: the
//                          median ms per frame of 60 frames after 20 warm-up frames; the note
//                          splits a frame (median of 15 more frames with glFinish between phases,
//                          the profiler's sections and the model's draw statistics).
//                          Target: ≤ 16.7 ms, i.e. ≥ 60 frames/s.
//   lab-frame-100k-MODE-cpu and -gl  the same profiled frames split in two (medians, ms): our CPU
//                          work — the timers around our own code: the step, the colour arrays and
//                          the CPU splat layer's rasterisation — and the rest of the frame, the GL
//                          calls and the wait for the driver (the depth read-back, the
//                          composite, the scene, glFinish). The page's `?bench=particles` (README
//                          "In the browser") prints the same rows, its GL being WebGL.
// --quick: 100,000 particles and 2 Mi-element triad arrays, 10 lab frames (numbers not comparable).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "app/lab_host.h"
#include "app/lab_registry.h"
#include "app/lab_session.h"
#include "bench/bench.h"
#include "core/profiler.h"
#include "core/thread_pool.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "labs/particles/model/particles_model.h"
#include "particles/particle_system.h"

namespace cglab {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double particle_steps_per_second(std::size_t count, int threads, int steps, int runs) {
  particles::ParticleParameters parameters;  // the default scene: 4 obstacles
  parameters.count = static_cast<long long>(count);
  ThreadPool pool(threads);
  particles::ParticleSystem system(parameters, 1, threads, &pool);
  system.step();  // first touch of every page, and the pool's threads started
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    for (int s = 0; s < steps; ++s) system.step();
    best = std::min(best, seconds_since(start));
  }
  return static_cast<double>(count) * steps / best;
}

double triad_bytes_per_second(std::size_t n, int threads, int runs) {
  // Plain arrays, not vectors, so that the first touch happens in the (parallel) initialisation.
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  ThreadPool pool(threads);
  constexpr std::size_t kChunk = 1 << 16;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  double* __restrict pa = a.get();
  const double* __restrict pb = b.get();
  const double* __restrict pc = c.get();
  pool.run(chunks, [&](std::size_t k) {
    for (std::size_t i = k * kChunk; i < std::min(n, (k + 1) * kChunk); ++i)
      a[i] = 0, b[i] = 1.0 + i % 7, c[i] = 2.0 - i % 5;
  });
  const double scalar = 3.0;
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    pool.run(chunks, [&](std::size_t k) {
      const std::size_t end = std::min(n, (k + 1) * kChunk);
      for (std::size_t i = k * kChunk; i < end; ++i) pa[i] = pb[i] + scalar * pc[i];
    });
    best = std::min(best, seconds_since(start));
  }
  volatile double sink = pa[n / 2];  // keeps the triad's result observable
  (void)sink;
  return 3.0 * sizeof(double) * static_cast<double>(n) / best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The lab's frame time per draw mode (see the header comment).
void lab_frames(bool quick, int threads, std::vector<BenchResult>& results) {
  constexpr int kWidth = 1280, kHeight = 720, kWarmUp = 20, kProfiled = 15;
  const int frames = quick ? 10 : 60;
  gl::HeadlessContext context(kWidth, kHeight);
  for (const char* mode : {"lines", "points", "billboards"}) {
    // The lab through the registry, profiled by a profiler of the bench's own (disabled until the
    // profiled frames), as the app hands one to every lab.
    Profiler profiler;
    LabContext lab_context = app_lab_context();
    lab_context.profiler = &profiler;
    LabHost host(*find_lab("particles"), lab_context, false);
    const auto& model = dynamic_cast<const ParticlesModel&>(host.model());
    host.controls().set("count=100000");
    host.controls().set(std::string("draw=") + mode);
    host.controls().set("threads=" + std::to_string(threads));  // the step, the colours and the splat bands
    const auto frame = [&host, &profiler] {
      host.step(1.0 / 60.0, dock_layout(kWidth, kHeight, false));
      glFinish();
      profiler.end_frame();
    };
    for (int i = 0; i < (quick ? 2 : kWarmUp); ++i) frame();
    std::vector<double> ms;
    for (int i = 0; i < frames; ++i) {
      const auto start = Clock::now();
      frame();
      ms.push_back(1000.0 * seconds_since(start));
    }
    profiler.set_enabled(true);
    std::vector<double> simulate, scene, fill, particles, splat, legend, fragments, whole, ours;
    const auto last_ms = [&profiler](const char* section) {
      const Profiler::Section* s = profiler.find(section);
      return s != nullptr ? s->last_ms : 0.0;
    };
    for (int i = 0; i < (quick ? 3 : kProfiled); ++i) {
      const auto start = Clock::now();
      frame();
      whole.push_back(1000.0 * seconds_since(start));
      simulate.push_back(last_ms("simulate")), scene.push_back(last_ms("scene")), fill.push_back(last_ms("fill"));
      particles.push_back(last_ms("particles")), splat.push_back(last_ms("splat")), legend.push_back(last_ms("legend"));
      fragments.push_back(static_cast<double>(model.draw_statistics().splat_fragments));
      ours.push_back(simulate.back() + fill.back() + splat.back());
    }
    const char* renderer = model.draw_statistics().cpu_splat ? "cpu splat layer" : "gl primitives";
    char note[320];
    std::snprintf(note, sizeof note,
                  "%.1f frames/s on %s; ms: step %.2f, scene %.2f, arrays %.2f, particles %.2f (cpu splat %.2f, %.0f "
                  "fragments), legend %.2f",
                  1000.0 / median(ms), renderer, median(simulate), median(scene), median(fill), median(particles),
                  median(splat), median(fragments), median(legend));
    results.push_back({std::string("lab-frame-100k-") + mode, threads, median(ms), "ms", note});
    std::vector<double> rest(whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) rest[i] = std::max(0.0, whole[i] - ours[i]);
    results.push_back({std::string("lab-frame-100k-") + mode + "-cpu", threads, median(ours), "ms",
                       "our code: step + colour arrays + cpu splat, median of the profiled frames"});
    results.push_back({std::string("lab-frame-100k-") + mode + "-gl", threads, median(rest), "ms",
                       "the rest of the profiled frames: GL calls, read-back, composite, glFinish"});
  }
}

}  // namespace

std::vector<BenchResult> bench_particles(const BenchOptions& options) {
  const std::size_t count = options.quick ? 100000 : 1000000;
  const std::size_t triad_n = options.quick ? (std::size_t(1) << 21) : (std::size_t(1) << 24);
  const int all = options.threads > 0 ? options.threads : hardware_threads();
  const double bytes = static_cast<double>(particles::kBytesPerParticleStep);

  std::vector<BenchResult> results;
  const double triad1 = triad_bytes_per_second(triad_n, 1, 5);
  const double triad_all = all > 1 ? triad_bytes_per_second(triad_n, all, 5) : triad1;
  for (const int threads : all > 1 ? std::vector<int>{1, all} : std::vector<int>{1}) {
    const double rate = particle_steps_per_second(count, threads, options.quick ? 3 : 10, 3);
    const double bound = (threads == 1 ? triad1 : triad_all) / bytes;
    // The triad's memory carries 32 bytes per element, not the 24 STREAM counts: its stores first
    // read their lines (write-allocate). The update's 112 bytes are all carried (it writes only lines
    // it has read), so the stricter figure compares like with like.
    char note[192];
    std::snprintf(note, sizeof note,
                  "%.0f%% of the bandwidth bound %.4g steps/s (%.0f%% counting the triad's write-allocate)",
                  100.0 * rate / bound, bound, 100.0 * rate / (bound * 4.0 / 3.0));
    results.push_back({"update-1m-4-obstacles", threads, rate, "particle-steps/s", note});
  }
  results.push_back({"triad-bandwidth", 1, triad1, "bytes/s", "STREAM triad, 24 bytes per element"});
  if (all > 1) results.push_back({"triad-bandwidth", all, triad_all, "bytes/s", "STREAM triad, 24 bytes per element"});
  results.push_back({"bytes-per-particle-step", 1, bytes, "bytes", "7 doubles + life read, 6 doubles + life written"});
  lab_frames(options.quick, all, results);
  return results;
}

}  // namespace cglab
