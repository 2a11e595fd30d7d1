// Assignment 1's triangle scan conversion (see scan_convert.h for the rules and their exactness).
// Read scan_convert_reference.cpp first: the same algorithm plainly, in doubles, as the spec words
// it; this file is that algorithm made fast and is tested to set exactly the same pixels.
#include "raster/scan_convert.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <utility>

#include "core/error.h"
#include "raster/span_fill.h"

namespace cglab::raster {

namespace {

using i64 = std::int64_t;
using i32 = std::int32_t;

// ⌊a / b⌋ for b > 0 (C++ division truncates toward zero).
template <typename Int> Int floor_div(Int a, Int b) {
  const Int q = a / b;
  return (a % b < 0) ? q - 1 : q;
}

// A color as the span arithmetic holds it (span_fill.h).
Levels levels(const Vec3d& c) { return Levels{float(c.x), float(c.y), float(c.z), 0.0f}; }

// One edge's intersection with successive scan lines, the spec's DDA: at each line up, x grows by
// the precomputed ratio dx/dy and the color by dC/dy. x is held exactly as whole + remainder/dy
// (0 ≤ remainder < dy), the ratio likewise as whole_step + remainder_step/dy; the color as three
// floats in one vector, in span_fill.h's fixed-point units (their rounding, even over 16384 lines,
// stays far below a level). Every field fits 32 bits: |x| ≤ kMaxCoordinate, dy ≤ 2·kMaxCoordinate
// and remainder + remainder_step < 2·dy < 2^31. The walk keeps two of these as locals: a plain
// aggregate the compiler holds in registers (the pixel stores, being bytes, could alias anything
// in memory).
struct EdgeWalk {
  i32 whole = 0, remainder = 0, dy = 1, whole_step = 0, remainder_step = 0;
  float inverse_dy = 0;  // for the color arithmetic only; x itself is exact
  Levels color{}, color_step{};

  void next_line() {
    remainder += remainder_step;
    // The carry without a branch: it is as unpredictable as the edge's slope is irregular.
    const bool carry = remainder >= dy;
    remainder -= carry ? dy : 0;
    whole += whole_step + carry;
    color += color_step;
  }
  i32 ceil_x() const { return whole + (remainder != 0); }
  i32 floor_x() const { return whole; }
  // ⌈x⌉ − x.
  float lead() const { return float(remainder != 0) - float(remainder) * inverse_dy; }
  double x() const { return double(whole) + double(remainder) / double(dy); }
  // x and dx/dy to float precision in their fractions: enough to weigh colors, without a division.
  double approximate_x() const { return double(whole) + double(float(remainder) * inverse_dy); }
  double approximate_slope() const { return double(whole_step) + double(float(remainder_step) * inverse_dy); }
};

// The edge from `a` to `b` (a.y ≤ b.y) at scan line y ≥ a.y, reached analytically rather than by
// walking the lines before it. A horizontal edge is only asked for its own line: x = a.x and a's
// color, with no ratio computed. Colors are in span units; `inverse_dy` is 1/(b.y − a.y) (0 for a
// horizontal edge), computed by the caller for the three edges at once.
[[gnu::always_inline]] inline EdgeWalk start_edge(const Vertex& a, const Vertex& b, Levels a_color, Levels b_color,
                                                  float inverse_dy, int y) {
  EdgeWalk edge;
  edge.whole = a.x;
  edge.color = a_color;
  const i32 dy = b.y - a.y, dx = b.x - a.x;  // |dx|, dy ≤ 2·kMaxCoordinate
  if (dy == 0) return edge;
  edge.dy = dy;
  edge.inverse_dy = inverse_dy;
  edge.whole_step = floor_div(dx, dy);
  edge.remainder_step = dx - edge.whole_step * dy;
  edge.color_step = (b_color - a_color) * inverse_dy;
  if (y == a.y) [[likely]]  // the walk starts at the edge's first line
    return edge;
  // Clipped below: start at line y directly. lines·dx needs 64 bits; the quotient is back within
  // the edge's x range.
  const i64 lines = i64(y) - a.y, travel = lines * dx;
  const i64 q = floor_div<i64>(travel, dy);
  edge.whole = i32(a.x + q);
  edge.remainder = i32(travel - q * dy);
  edge.color = to_span_units(levels(a.color + (b.color - a.color) * (double(lines) / double(dy))));
  return edge;
}

// The y order of three vertices a, b, c (indices 0, 1, 2; ties keep the input order), looked up by
// the three comparisons b < a, c < a, c < b as bits 0, 1, 2 — no branches, since the order of
// random triangles is unpredictable. Impossible combinations (b < a ≤ c < b ...) map anywhere.
constexpr std::array<std::array<int, 3>, 8> kYOrder = [] {
  std::array<std::array<int, 3>, 8> table{};
  for (int key = 0; key < 8; ++key) {
    const bool b_a = key & 1, c_a = key & 2, c_b = key & 4;
    // rank = how many vertices come before: those strictly lower, or equal and earlier.
    const int rank[3] = {int(b_a) + int(c_a), int(!b_a) + int(c_b), int(!c_a) + int(!c_b)};
    std::array<int, 3> order{0, 1, 2};
    if (rank[0] != rank[1] && rank[1] != rank[2] && rank[0] != rank[2])
      for (int k = 0; k < 3; ++k) order[std::size_t(rank[k])] = k;
    table[std::size_t(key)] = order;
  }
  return table;
}();

// One scan line's span as the walk sees it, before clipping. Colors in span units.
struct Span {
  i32 first;           // ⌈xL⌉
  i32 last;            // ⌊xR⌋
  float lead;          // ⌈xL⌉ − xL
  float width;         // xR − xL; exactly 0 when the two coincide
  Levels left_color;   // R_L (and G, B)
  Levels right_color;  // R_R
};

// Sets the span's pixels that lie in the frame buffer; returns the first and last set (first > last:
// none). ΔR = (R_R − R_L)/(xR − xL); the first pixel drawn gets R_L + (x_first − xL)·ΔR, which is
// the spec's R_L + (⌈xL⌉ − xL)·ΔR when the span is not clipped on the left. Without kClipX the
// caller guarantees 0 ≤ first and last < width (the whole triangle lies within the columns).
// `row` is the scan line's first byte, `width` the frame buffer's (passed rather than read from the
// frame, which the byte stores could alias).
template <bool kClipX>
[[gnu::always_inline]] inline std::pair<int, int> fill_clipped(std::uint8_t* row, int width, const Span& span) {
  const i32 first = kClipX ? std::max(span.first, 0) : span.first;
  const i32 last = kClipX ? std::min(span.last, width - 1) : span.last;
  if (kClipX && first > last) return {0, -1};
  // A zero width means xL = xR: at most one pixel, and no direction to interpolate in.
  const float per_x = span.width > 0 ? 1.0f / span.width : 0.0f;
  // x_first − xL ≤ xR − xL holds exactly; saying so keeps a one-pixel span whose width is a
  // rounding-sized sliver from extrapolating beyond R_R.
  const float offset = std::min((kClipX ? float(first - span.first) : 0.0f) + span.lead, span.width);
  const Levels delta = (span.right_color - span.left_color) * per_x;
  const Levels start = span.left_color + offset * delta;
  const int count = last - first + 1;
  // A one-pixel span needs no step — and near a vertex its ΔR may be huge (a tiny xR − xL), too
  // big for fixed point. From two pixels on xR − xL ≥ 1 and |ΔR| ≤ 255 levels.
  fill_span(row + std::size_t(first) * 3, count, span_gradient_from_units(start, count > 1 ? delta : Levels{}));
  return {first, last};
}

void record(ScanTrace* trace, int y, int half, double x_left, double x_right, std::pair<int, int> drawn,
            int ceil_x_left, int floor_x_right) {
  if (trace) trace->lines.push_back({y, half, x_left, x_right, drawn.first, drawn.second, ceil_x_left, floor_x_right});
}

// y0 = y1 = y2: "the second half should just draw one line" — the whole segment from the least to
// the greatest x, colored along it through the middle vertex (there is no unique affine function).
void draw_horizontal(FrameBuffer& frame, const Vertex* v[3], ScanTrace* trace) {
  if (v[1]->x < v[0]->x) std::swap(v[0], v[1]);
  if (v[2]->x < v[1]->x) std::swap(v[1], v[2]);
  if (v[1]->x < v[0]->x) std::swap(v[0], v[1]);
  const int y = v[0]->y;
  auto piece = [&](const Vertex& l, const Vertex& r) {
    return fill_clipped<true>(
        frame.row(y), frame.width(),
        {l.x, r.x, 0.0f, float(i64(r.x) - l.x), to_span_units(levels(l.color)), to_span_units(levels(r.color))});
  };
  const auto low = piece(*v[0], *v[1]);
  const auto high = piece(*v[1], *v[2]);
  const std::pair<int, int> drawn =
      low.first <= low.second ? std::pair{low.first, std::max(low.second, high.second)} : high;
  record(trace, y, 1, v[0]->x, v[2]->x, drawn, v[0]->x, v[2]->x);
}

// A non-horizontal triangle ready to walk: its y-sorted vertices, their colors in span units, 1/dy
// of L02, L01 and L12, which side L02 is on, and the visible scan lines.
struct TriangleWalk {
  std::uint8_t* pixels;  // row 0
  std::size_t stride;    // bytes per row
  int width;             // pixels per row
  bool zero_area;
  ScanTrace* trace;
  std::array<const Vertex*, 3> v;
  std::array<Levels, 3> color;
  Levels inverse_dy;
  bool long_edge_left;
  int y_first, y_last;
};

// Either a or b, field by field. (The compiler may branch on `first`; selecting by bit masks
// instead was tried, and cost more instructions than the mispredictions it saved.)
[[gnu::always_inline]] inline EdgeWalk pick(bool first, const EdgeWalk& a, const EdgeWalk& b) {
  EdgeWalk e;
  e.whole = first ? a.whole : b.whole;
  e.remainder = first ? a.remainder : b.remainder;
  e.dy = first ? a.dy : b.dy;
  e.whole_step = first ? a.whole_step : b.whole_step;
  e.remainder_step = first ? a.remainder_step : b.remainder_step;
  e.inverse_dy = first ? a.inverse_dy : b.inverse_dy;
  e.color = first ? a.color : b.color;
  e.color_step = first ? a.color_step : b.color_step;
  return e;
}

// Walks scan lines y_begin … y_end between `left` and `right`, leaving both past y_end.
// xR − xL is carried along in double (from the edges' positions at the start, then the two
// slopes' difference per line): it only weighs colors, and saves two fractions per line.
template <bool kClipX, bool kTrace> [[gnu::always_inline]] inline void walk_lines(const TriangleWalk& t, EdgeWalk& left,
                                                                                  EdgeWalk& right, int half,
                                                                                  int y_begin, int y_end) {
  const double width_scale = t.zero_area ? 0.0 : 1.0;  // a zero-area triangle's edges coincide
  double span_width = width_scale * (right.approximate_x() - left.approximate_x());
  const double width_step = width_scale * (right.approximate_slope() - left.approximate_slope());
  std::uint8_t* row = t.pixels + std::size_t(y_begin) * t.stride;
  for (int y = y_begin; y <= y_end; ++y, row += t.stride) {
    const i32 first = left.ceil_x(), last = right.floor_x();
    std::pair<int, int> drawn{0, -1};
    if (first <= last)  // the rest only for lines that hold a pixel center
      drawn =
          fill_clipped<kClipX>(row, t.width, {first, last, left.lead(), float(span_width), left.color, right.color});
    if constexpr (kTrace) record(t.trace, y, half, left.x(), right.x(), drawn, first, last);
    left.next_line();
    right.next_line();
    span_width += width_step;
  }
}

template <bool kClipX, bool kTrace> void walk_triangle(const TriangleWalk& t) {
  const Vertex &v0 = *t.v[0], &v1 = *t.v[1], &v2 = *t.v[2];
  const bool long_left = t.long_edge_left;
  EdgeWalk long_edge = start_edge(v0, v2, t.color[0], t.color[2], t.inverse_dy[0], t.y_first);
  int y = t.y_first;
  if (y < v1.y) {  // scan lines y0 … y1−1: L01 and L02 (none when y0 = y1)
    const EdgeWalk edge01 = start_edge(v0, v1, t.color[0], t.color[1], t.inverse_dy[1], y);
    EdgeWalk left = pick(long_left, long_edge, edge01), right = pick(long_left, edge01, long_edge);
    const int y_end = std::min(v1.y - 1, t.y_last);
    walk_lines<kClipX, kTrace>(t, left, right, 0, y, y_end);
    long_edge = pick(long_left, left, right);
    y = y_end + 1;
  }
  if (y <= t.y_last) {  // scan lines y1 … y2: L12 and L02 (one line when y1 = y2)
    const EdgeWalk edge12 = start_edge(v1, v2, t.color[1], t.color[2], t.inverse_dy[2], y);
    EdgeWalk left = pick(long_left, long_edge, edge12), right = pick(long_left, edge12, long_edge);
    walk_lines<kClipX, kTrace>(t, left, right, 1, y, t.y_last);
  }
}

// Coordinates within ±kMaxCoordinate.
bool coordinates_acceptable(const Vertex& v) {
  // x ∈ [−k, k] ⇔ x + k ∈ [0, 2k]: one unsigned comparison (in unsigned arithmetic, which wraps).
  const auto within = [](int value) {
    return std::uint32_t(value) + std::uint32_t(kMaxCoordinate) <= 2u * kMaxCoordinate;
  };
  return int(within(v.x)) & int(within(v.y));  // & rather than &&: no branch
}

// Colors in 0 … 255 as the span arithmetic holds them, rounded to float (a value that fails here
// fails in double too; NaN fails): every interpolated value is then a convex combination of them,
// as span_fill.h requires.
bool colors_acceptable(Levels c0, Levels c1, Levels c2) {
  const auto ok = (c0 >= 0.0f) & (c0 <= 255.0f) & (c1 >= 0.0f) & (c1 <= 255.0f) & (c2 >= 0.0f) & (c2 <= 255.0f);
  return (ok[0] & ok[1] & ok[2]) != 0;
}

[[noreturn]] void refuse(const Vertex& a, const Vertex& b, const Vertex& c) {
  for (const Vertex* p : {&a, &b, &c}) {
    if (!coordinates_acceptable(*p))
      throw Error("triangle vertex (" + std::to_string(p->x) + ", " + std::to_string(p->y) + ") is beyond ±" +
                  std::to_string(kMaxCoordinate));
    const Levels color = levels(p->color);
    if (!colors_acceptable(color, color, color))
      throw Error("triangle vertex color (" + std::to_string(p->color.x) + ", " + std::to_string(p->color.y) + ", " +
                  std::to_string(p->color.z) + ") is outside 0..255");
  }
  throw Error("unacceptable triangle");  // not reached: some vertex failed above
}

}  // namespace

void scan_convert_triangle(FrameBuffer& frame, const Vertex& a, const Vertex& b, const Vertex& c, ScanTrace* trace) {
  const Levels colors[3] = {levels(a.color), levels(b.color), levels(c.color)};
  if (!(int(coordinates_acceptable(a)) & int(coordinates_acceptable(b)) & int(coordinates_acceptable(c)) &
        int(colors_acceptable(colors[0], colors[1], colors[2])))) [[unlikely]]
    refuse(a, b, c);

  // Order by y by comparing and exchanging pointers; the vertices themselves never move.
  const Vertex* const input[3] = {&a, &b, &c};
  const auto& order = kYOrder[std::size_t(int(b.y < a.y) | int(c.y < a.y) << 1 | int(c.y < b.y) << 2)];
  const Vertex* v[3] = {input[order[0]], input[order[1]], input[order[2]]};
  if (trace) {
    trace->lines.clear();
    for (int k = 0; k < 3; ++k) trace->order[k] = order[std::size_t(k)];
  }
  const Vertex &v0 = *v[0], &v1 = *v[1], &v2 = *v[2];
  const int height = frame.height();
  if (v2.y < 0 || v0.y >= height) return;  // entirely above or below the frame buffer

  // Side of L02 (directed upward) that vertex 1 lies on: cross(v2 − v0, v1 − v0) > 0 is the left.
  // Zero area counts as "left", so that R_L then comes from L01/L12, the edges through vertex 1.
  const i64 side = (i64(v2.x) - v0.x) * (i64(v1.y) - v0.y) - (i64(v2.y) - v0.y) * (i64(v1.x) - v0.x);
  const bool long_edge_left = side < 0;
  if (trace) trace->long_edge_left = long_edge_left;
  if (v0.y == v2.y) {
    draw_horizontal(frame, v, trace);
    return;
  }

  // The three edges' 1/dy in one vector division (a horizontal edge divides by 1 and is not used).
  const Levels dys{float(v2.y - v0.y), float(v1.y - v0.y), float(v2.y - v1.y), 1.0f};
  const Levels inverse_dy = 1.0f / (dys - __builtin_convertvector(dys == 0.0f, Levels));  // true is −1
  const TriangleWalk walk{
      frame.row(0),
      frame.row_bytes(),
      frame.width(),
      side == 0,
      trace,
      {&v0, &v1, &v2},
      {to_span_units(colors[order[0]]), to_span_units(colors[order[1]]), to_span_units(colors[order[2]])},
      inverse_dy,
      long_edge_left,
      std::max(v0.y, 0),
      std::min(v2.y, height - 1)};
  // Clipping in x only where a vertex lies outside the columns (a triangle is their convex hull).
  const bool clip_x = std::min({v0.x, v1.x, v2.x}) < 0 || std::max({v0.x, v1.x, v2.x}) >= frame.width();
  if (trace)
    walk_triangle<true, true>(walk);
  else if (clip_x)
    walk_triangle<true, false>(walk);
  else
    walk_triangle<false, false>(walk);
}

}  // namespace cglab::raster
