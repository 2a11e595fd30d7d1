// `cglab bench raster` (docs/reference.md, "Benchmarks"; issue "Lab 1", Performance): the Assignment 1
// scan converter against Mesa's llvmpipe drawing the same triangles, measured in the same run.
//   large-triangles   1000 triangles, each half of a 1024×1024 frame buffer (two corners of one
//                     side and a random point on the opposite side), pixels/s;
//   small-triangles   1,000,000 triangles of about 10 pixels each (random shapes in a 7×7 box with
//                     8 … 12 pixel centers inside, anywhere in the frame buffer), triangles/s;
// random vertex colors, seed 1; single-threaded; best of 3 runs (1 with --quick).
// Time is the CPU time of the calling thread, on which both renderers do all their work (llvmpipe
// with no rasterizer threads): on a shared, loaded machine the wall clock mostly measures the
// other processes, while the thread's CPU time still compares the two renderers fairly.
//   peer-llvmpipe-*   the same triangles through llvmpipe on one thread (LP_NUM_THREADS=0, set
//                     before the headless EGL context is made): smooth shading, client vertex
//                     arrays (float x, y at pixel centers; unsigned-byte RGB), one glDrawArrays,
//                     glFinish — timed from the draw call to the end of glFinish.
// Pixels are counted exactly by Pick's theorem (pixel centers in the closed triangle = area +
// boundary lattice points/2 + 1), the same count for both renderers.
// --quick: 20 large and 20,000 small triangles (numbers not comparable).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include <time.h>

#include "bench/bench.h"
#include "core/rng.h"
#include "gl/gl.h"
#include "gl/headless_context.h"
#include "raster/scan_convert.h"

namespace cglab {

namespace {

using raster::Triangle;
using raster::Vertex;

constexpr int kSide = 1024;

// The calling thread's CPU time; wall time where there is no such clock (the page: WebAssembly
// has none, README "In the browser").
double thread_seconds() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) clock_gettime(CLOCK_MONOTONIC, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

Vec3d random_color(Rng& rng) {
  return {double(rng.integer(0, 255)), double(rng.integer(0, 255)), double(rng.integer(0, 255))};
}

// Pixel centers in the closed triangle, by Pick's theorem: A + B/2 + 1 (A area, B boundary points).
long long lattice_points(const Triangle& t) {
  const long long twice_area =
      std::llabs((long long)(t[1].x - t[0].x) * (t[2].y - t[0].y) - (long long)(t[2].x - t[0].x) * (t[1].y - t[0].y));
  long long boundary = 0;
  for (int k = 0; k < 3; ++k) {
    const Vertex &a = t[std::size_t(k)], &b = t[std::size_t((k + 1) % 3)];
    boundary += std::gcd(std::abs(b.x - a.x), std::abs(b.y - a.y));
  }
  return (twice_area + boundary) / 2 + 1;
}

struct Workload {
  std::vector<Triangle> triangles;
  long long pixels = 0;
};

Workload large_triangles(Rng& rng, int count) {
  Workload w;
  const int m = kSide - 1;
  for (int i = 0; i < count; ++i) {
    const int apex = int(rng.integer(0, m));
    Triangle t;
    switch (rng.integer(0, 3)) {  // base on the bottom, top, left or right side
      case 0:
        t = {Vertex{0, 0, {}}, Vertex{m, 0, {}}, Vertex{apex, m, {}}};
        break;
      case 1:
        t = {Vertex{0, m, {}}, Vertex{apex, 0, {}}, Vertex{m, m, {}}};
        break;
      case 2:
        t = {Vertex{0, 0, {}}, Vertex{m, apex, {}}, Vertex{0, m, {}}};
        break;
      default:
        t = {Vertex{m, 0, {}}, Vertex{m, m, {}}, Vertex{0, apex, {}}};
        break;
    }
    for (Vertex& v : t) v.color = random_color(rng);
    w.pixels += lattice_points(t);
    w.triangles.push_back(t);
  }
  return w;
}

Workload small_triangles(Rng& rng, int count) {
  Workload w;
  while (int(w.triangles.size()) < count) {
    const int x = int(rng.integer(0, kSide - 7)), y = int(rng.integer(0, kSide - 7));
    Triangle t;
    for (Vertex& v : t) v = {x + int(rng.integer(0, 6)), y + int(rng.integer(0, 6)), random_color(rng)};
    const long long pixels = lattice_points(t);
    if (pixels < 8 || pixels > 12) continue;
    w.pixels += pixels;
    w.triangles.push_back(t);
  }
  return w;
}

double best_of(int runs, const auto& run) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) best = std::min(best, run());
  return best;
}

double scan_convert_seconds(const Workload& w, int runs) {
  raster::FrameBuffer frame(kSide, kSide);
  return best_of(runs, [&] {
    const double start = thread_seconds();
    for (const Triangle& t : w.triangles) raster::scan_convert_triangle(frame, t[0], t[1], t[2]);
    return thread_seconds() - start;
  });
}

// The same triangles through the current GL context: one glDrawArrays of client arrays.
[[maybe_unused]] double llvmpipe_seconds(const Workload& w, int runs) {
  std::vector<float> positions;
  std::vector<std::uint8_t> colors;
  positions.reserve(w.triangles.size() * 6);
  colors.reserve(w.triangles.size() * 9);
  for (const Triangle& t : w.triangles)
    for (const Vertex& v : t) {
      positions.push_back(float(v.x) + 0.5f);  // pixel centers, as in the frame buffer
      positions.push_back(float(v.y) + 0.5f);
      for (int c = 0; c < 3; ++c) colors.push_back(std::uint8_t(v.color[std::size_t(c)]));
    }
  glVertexPointer(2, GL_FLOAT, 0, positions.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors.data());
  glDrawArrays(GL_TRIANGLES, 0, 3);  // compiles llvmpipe's shaders outside the timing
  glFinish();
  return best_of(runs, [&] {
    const double start = thread_seconds();
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(w.triangles.size() * 3));
    glFinish();
    return thread_seconds() - start;
  });
}

[[maybe_unused]] std::string ratio_note(double ours, double peer) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2fx llvmpipe (1 thread)", ours / peer);
  return text;
}

}  // namespace

std::vector<BenchResult> bench_raster(const BenchOptions& options) {
  const int runs = options.quick ? 1 : 3;
  Rng rng(1);
  const Workload large = large_triangles(rng, options.quick ? 20 : 1000);
  const Workload small = small_triangles(rng, options.quick ? 20000 : 1000000);

  const double ours_large = double(large.pixels) / scan_convert_seconds(large, runs);
  const double ours_small = double(small.triangles.size()) / scan_convert_seconds(small, runs);
#ifdef __EMSCRIPTEN__
  // The page's GL is WebGL on whatever the browser draws with, no llvmpipe: no peer rows.
  return {{"large-triangles", 1, ours_large, "pixels/s", "the page: wall time"},
          {"small-triangles", 1, ours_small, "triangles/s", "the page: wall time"}};
#else

  // llvmpipe reads LP_NUM_THREADS when its screen is created: 0 renders on the calling thread.
  setenv("LP_NUM_THREADS", "0", 1);
  gl::HeadlessContext context(kSide, kSide);
  const std::string renderer = gl::renderer_description();
  glViewport(0, 0, kSide, kSide);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kSide, 0, kSide, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  const double peer_large = double(large.pixels) / llvmpipe_seconds(large, runs);
  const double peer_small = double(small.triangles.size()) / llvmpipe_seconds(small, runs);

  char mean[96];
  std::snprintf(mean, sizeof mean, "; %.1f pixels per triangle", double(small.pixels) / double(small.triangles.size()));
  return {
      {"large-triangles", 1, ours_large, "pixels/s", ratio_note(ours_large, peer_large)},
      {"small-triangles", 1, ours_small, "triangles/s", ratio_note(ours_small, peer_small) + mean},
      {"peer-llvmpipe-large-triangles", 1, peer_large, "pixels/s", renderer},
      {"peer-llvmpipe-small-triangles", 1, peer_small, "triangles/s", renderer},
  };
#endif
}

}  // namespace cglab
