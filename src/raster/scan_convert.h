// Scan conversion of one smoothly shaded triangle into the simulated frame buffer — Assignment 1's
// algorithm, to the letter:
//   * the three vertices are ordered by y (y0 ≤ y1 ≤ y2) by comparing, without moving them;
//   * scan lines y0 … y1−1 lie between L01 and L02, scan lines y1 … y2 between L12 and L02;
//     on each line the pixels ⌈xL⌉ … ⌊xR⌋ are set;
//   * each edge's intersection x is tracked incrementally (DDA) with the precomputed ratio dx/dy;
//   * colors are interpolated incrementally along both edges (R_L, R_R) and along each span, which
//     starts at R_L + (⌈xL⌉ − xL)·ΔR with ΔR = (R_R − R_L)/(xR − xL);
//   * L02 may lie left or right of the other two edges: which one is decided by the side of L02
//     that vertex 1 lies on;
//   * y0 = y1 skips the first half, y1 = y2 makes the second half one line: no ratio ever divides
//     by zero.
//
// Exactness. Vertices are integer pixel coordinates, so every intersection xL, xR is a rational
// number with the edge's dy as denominator. The DDA adds the ratio dx/dy kept as an exact mixed
// number (whole part and remainder over dy — the incremental form of the precomputed ratio), so
// ⌈xL⌉ and ⌊xR⌋ are exact: a pixel is set exactly when its center lies in the closed triangle.
// Consequences, all tested:
//   * an edge shared by two triangles: pixels exactly on it belong to both (the rule is inclusive
//     at both ends), so the later triangle overwrites them; no pixel is left out between the two;
//   * a zero-area triangle sets exactly the pixels on the segment it spans (lattice points), and a
//     triangle of three coincident points sets that one pixel;
//   * colors: along an edge they are the linear interpolation of its two vertices, and a span's
//     interpolation between R_L and R_R is therefore the affine function of the vertex colors at
//     the pixel (within one level after rounding). A zero-area triangle has no unique affine
//     function; its colors are interpolated along the segment through the middle vertex
//     (y-sorted; x-sorted for a horizontal one), so each vertex keeps its own color.
//
// Clipping. Vertices may lie anywhere within ±kMaxCoordinate. The walk starts at the first visible
// scan line (the DDA is advanced there analytically, invisible lines are never visited) and each
// span is clipped to the frame buffer before its inner loop (span_fill.h) — a test compiled out
// for triangles whose three vertices lie within the columns, which their spans then do too.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/math/vec.h"
#include "raster/frame_buffer.h"

namespace cglab::raster {

// Vertex coordinates beyond this magnitude are refused (products of differences stay exact in
// 64-bit integers far below that limit; the contract asks for ±10^6).
constexpr int kMaxCoordinate = 100'000'000;

struct Vertex {
  int x = 0, y = 0;  // frame-buffer pixel, y from the bottom
  Vec3d color;       // levels 0 … 255
};

using Triangle = std::array<Vertex, 3>;

// What the teaching overlay shows for one visible scan line.
struct TracedScanLine {
  int y = 0;
  int half = 0;       // 0: between L01 and L02; 1: between L12 and L02
  double x_left = 0;  // xL and xR (exact up to double rounding; not clipped)
  double x_right = 0;
  int first = 0;  // pixels set: first … last, clipped to the frame buffer; first > last: none
  int last = -1;
  int ceil_x_left = 0;     // ⌈xL⌉ and ⌊xR⌋ exactly, before clipping (ceil_x_left > floor_x_right:
  int floor_x_right = -1;  // no pixel center on the line)
};

struct ScanTrace {
  int order[3] = {0, 1, 2};           // input indices of the y-sorted vertices 0, 1, 2
  bool long_edge_left = false;        // L02 is the left edge (vertex 1 lies right of it)
  std::vector<TracedScanLine> lines;  // visible scan lines, bottom to top
};

// Draws the triangle; with `trace`, also records each visible scan line (trace is overwritten).
// Throws cglab::Error if a coordinate exceeds kMaxCoordinate in magnitude or a color channel is
// outside 0 … 255 (or NaN) — so nothing drawn can be NaN or wrap around.
void scan_convert_triangle(FrameBuffer& frame, const Vertex& a, const Vertex& b, const Vertex& c,
                           ScanTrace* trace = nullptr);

}  // namespace cglab::raster
