// `cglab bench particles` (CONTRACTS.md "Benchmarks"; issue "Performance"): the particle update
// against the machine's memory bandwidth, measured in the same run.
//   update-1m-4-obstacles  1,000,000 particles of the default scene (its 4 obstacles, seed 1),
//                          particle-steps/s, best of 3 runs of 10 steps, threads 1 and all;
//   triad-bandwidth        STREAM triad a[i] = b[i] + s·c[i] over 3 × 16 Mi doubles (384 MiB),
//                          bytes/s counted as STREAM does (24 bytes per element), best of 5,
//                          threads 1 and all;
//   bytes-per-particle-step the bytes one particle-step must read and write (112), so that
//                          bandwidth / bytes is the bound the update is compared with (the note).
// --quick: 100,000 particles and 2 Mi-element triad arrays (numbers not comparable).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "app/bench.h"
#include "particles/particle_system.h"
#include "particles/thread_pool.h"

namespace cglab {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double particle_steps_per_second(std::size_t count, int threads, int steps, int runs) {
  particles::ParticleParameters parameters;  // the default scene: 4 obstacles
  parameters.count = static_cast<long long>(count);
  particles::ParticleSystem system(parameters, 1, threads);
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
  particles::ThreadPool pool(threads);
  constexpr std::size_t kChunk = 1 << 16;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  double* __restrict pa = a.get();
  const double* __restrict pb = b.get();
  const double* __restrict pc = c.get();
  pool.run(chunks, [&](std::size_t k) {
    for (std::size_t i = k * kChunk; i < std::min(n, (k + 1) * kChunk); ++i) a[i] = 0, b[i] = 1.0 + i % 7, c[i] = 2.0 - i % 5;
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

}  // namespace

std::vector<BenchResult> bench_particles(const BenchOptions& options) {
  const std::size_t count = options.quick ? 100000 : 1000000;
  const std::size_t triad_n = options.quick ? (std::size_t(1) << 21) : (std::size_t(1) << 24);
  const int all = options.threads > 0 ? options.threads : particles::ThreadPool::hardware_threads();
  const double bytes = static_cast<double>(particles::kBytesPerParticleStep);

  std::vector<BenchResult> results;
  const double triad1 = triad_bytes_per_second(triad_n, 1, 5);
  const double triad_all = all > 1 ? triad_bytes_per_second(triad_n, all, 5) : triad1;
  for (const int threads : all > 1 ? std::vector<int>{1, all} : std::vector<int>{1}) {
    const double rate = particle_steps_per_second(count, threads, options.quick ? 3 : 10, 3);
    const double bound = (threads == 1 ? triad1 : triad_all) / bytes;
    char note[128];
    std::snprintf(note, sizeof note, "%.0f%% of the bandwidth bound %.4g steps/s", 100.0 * rate / bound, bound);
    results.push_back({"update-1m-4-obstacles", threads, rate, "particle-steps/s", note});
  }
  results.push_back({"triad-bandwidth", 1, triad1, "bytes/s", "STREAM triad, 24 bytes per element"});
  if (all > 1) results.push_back({"triad-bandwidth", all, triad_all, "bytes/s", "STREAM triad, 24 bytes per element"});
  results.push_back({"bytes-per-particle-step", 1, bytes, "bytes", "7 doubles + life read, 6 doubles + life written"});
  return results;
}

}  // namespace cglab
