// Assignment 1's triangle scan conversion (see scan_convert.h for the rules and their exactness).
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

// ⌊a / b⌋ for b > 0 (C++ division truncates toward zero).
i64 floor_div(i64 a, i64 b) {
  const i64 q = a / b;
  return (a % b < 0) ? q - 1 : q;
}

// A color as the span arithmetic holds it (span_fill.h).
Levels levels(const Vec3d& c) { return Levels{float(c.x), float(c.y), float(c.z), 0.0f}; }

std::int32_t floor_div32(std::int32_t a, std::int32_t b) {
  const std::int32_t q = a / b;
  return (a % b < 0) ? q - 1 : q;
}

// One edge's intersection with successive scan lines, the spec's DDA: at each line up, x grows by
// the precomputed ratio dx/dy and the color by dC/dy. x is held exactly as whole + remainder/dy
// (0 ≤ remainder < dy), the ratio likewise as whole_step + remainder_step/dy; the color as three
// floats in one vector (their rounding, even over 16384 lines, stays far below a level).
class EdgeWalk {
 public:
  // The edge from `a` to `b` (a.y ≤ b.y) at scan line y, reached analytically rather than by
  // walking the lines before it. A horizontal edge is only asked for its own line: x = a.x and
  // a's color, with no ratio computed.
  EdgeWalk(const Vertex& a, const Vertex& b, int y) : color_(levels(a.color)) {
    const i64 dy = i64(b.y) - a.y, dx = i64(b.x) - a.x;
    if (dy == 0) {
      whole_ = a.x;
      return;
    }
    dy_ = dy;
    inverse_dy_ = 1.0 / double(dy);
    // |dx|, dy ≤ 2·kMaxCoordinate fit 32 bits, whose division is the faster one.
    whole_step_ = floor_div32(std::int32_t(dx), std::int32_t(dy));
    remainder_step_ = dx - whole_step_ * dy;
    const Vec3d color_change = b.color - a.color;
    color_step_ = levels(color_change * inverse_dy_);
    const i64 lines = i64(y) - a.y;
    if (lines == 0) {
      whole_ = a.x;
      return;
    }
    const i64 travel = lines * dx;  // |lines|, |dx| ≤ 2·kMaxCoordinate: exact in 64 bits
    const i64 q = floor_div(travel, dy);
    whole_ = a.x + q;
    remainder_ = travel - q * dy;
    color_ = levels(a.color + color_change * (double(lines) / double(dy)));
  }

  void next_line() {
    remainder_ += remainder_step_;
    // The carry without a branch: it is as unpredictable as the edge's slope is irregular.
    const bool carry = remainder_ >= dy_;
    remainder_ -= carry ? dy_ : 0;
    whole_ += whole_step_ + carry;
    color_ += color_step_;
  }

  i64 ceil_x() const { return whole_ + (remainder_ != 0); }
  i64 floor_x() const { return whole_; }
  double x() const { return double(whole_) + fraction(); }
  Levels color() const { return color_; }

  // x(right) − x(left), with the whole parts subtracted exactly first (x may be near ±10^6).
  friend double distance(const EdgeWalk& left, const EdgeWalk& right) {
    // Evaluated without branches (& not &&): near a vertex both outcomes are common.
    const bool same = (left.whole_ == right.whole_) & (left.remainder_ * right.dy_ == right.remainder_ * left.dy_);
    const double d = double(right.whole_ - left.whole_) + (right.fraction() - left.fraction());
    return d * double(!same);  // a product, not a select, which GCC would compile to a branch
  }
  // ⌈x⌉ − x (fraction() is 0 exactly when the remainder is).
  double lead() const { return double(remainder_ != 0) - fraction(); }

 private:
  double fraction() const { return double(remainder_) * inverse_dy_; }

  i64 whole_ = 0, remainder_ = 0, dy_ = 1, whole_step_ = 0, remainder_step_ = 0;
  double inverse_dy_ = 0;
  Levels color_{}, color_step_{};
};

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

// One scan line's span as the walk sees it, before clipping.
struct Span {
  i64 first;          // ⌈xL⌉
  i64 last;           // ⌊xR⌋
  double lead;        // ⌈xL⌉ − xL
  double width;       // xR − xL; exactly 0 when the two coincide
  Levels left_color;   // R_L (and G, B)
  Levels right_color;  // R_R
};

// Sets the span's pixels that lie in the frame buffer; returns the first and last set (first > last:
// none). ΔR = (R_R − R_L)/(xR − xL); the first pixel drawn gets R_L + (x_first − xL)·ΔR, which is
// the spec's R_L + (⌈xL⌉ − xL)·ΔR when the span is not clipped on the left.
// `row` is the scan line's first byte, `width` the frame buffer's (passed rather than read from the
// frame, which the byte stores could alias).
inline std::pair<int, int> fill_clipped(std::uint8_t* row, int width, const Span& span) {
  const i64 first = std::max<i64>(span.first, 0);
  const i64 last = std::min<i64>(span.last, width - 1);
  if (first > last) return {0, -1};
  // A zero width means xL = xR: at most one pixel, and no direction to interpolate in.
  const float per_x = span.width > 0 ? float(1.0 / span.width) : 0.0f;
  // x_first − xL ≤ xR − xL holds exactly; saying so keeps a one-pixel span whose width is a
  // rounding-sized sliver from extrapolating beyond R_R.
  const float offset = float(std::min(double(first - span.first) + span.lead, span.width));
  const Levels delta = (span.right_color - span.left_color) * per_x;
  const Levels start = span.left_color + offset * delta;
  const int count = int(last - first + 1);
  // A one-pixel span needs no step — and near a vertex its ΔR may be huge (a tiny xR − xL), too
  // big for fixed point. From two pixels on xR − xL ≥ 1 and |ΔR| ≤ 255.
  fill_span(row + first * 3, count, make_span_gradient(start, count > 1 ? delta : Levels{}));
  return {int(first), int(last)};
}

void record(ScanTrace* trace, int y, int half, double x_left, double x_right, std::pair<int, int> drawn) {
  if (trace) trace->lines.push_back({y, half, x_left, x_right, drawn.first, drawn.second});
}

// y0 = y1 = y2: "the second half should just draw one line" — the whole segment from the least to
// the greatest x, colored along it through the middle vertex (there is no unique affine function).
void draw_horizontal(FrameBuffer& frame, const Vertex* v[3], ScanTrace* trace) {
  if (v[1]->x < v[0]->x) std::swap(v[0], v[1]);
  if (v[2]->x < v[1]->x) std::swap(v[1], v[2]);
  if (v[1]->x < v[0]->x) std::swap(v[0], v[1]);
  const int y = v[0]->y;
  auto piece = [&](const Vertex& l, const Vertex& r) {
    return fill_clipped(frame.row(y), frame.width(), {l.x, r.x, 0.0, double(r.x) - l.x, levels(l.color), levels(r.color)});
  };
  const auto low = piece(*v[0], *v[1]);
  const auto high = piece(*v[1], *v[2]);
  const std::pair<int, int> drawn = low.first <= low.second ? std::pair{low.first, std::max(low.second, high.second)} : high;
  record(trace, y, 1, v[0]->x, v[2]->x, drawn);
}

// Coordinates within ±kMaxCoordinate, and colors in 0 … 255 (which makes every interpolated value
// a convex combination of them, as span_fill.h requires; NaN fails too). Evaluated without
// branches, since every triangle pays for it.
bool acceptable(const Vertex& v) {
  const auto within = [](double value, double low, double high) { return (value >= low) & (value <= high); };
  return within(v.x, -kMaxCoordinate, kMaxCoordinate) & within(v.y, -kMaxCoordinate, kMaxCoordinate) &
         within(v.color.x, 0, 255) & within(v.color.y, 0, 255) & within(v.color.z, 0, 255);
}

[[noreturn]] void refuse(const Vertex& a, const Vertex& b, const Vertex& c) {
  for (const Vertex* p : {&a, &b, &c}) {
    if (std::abs(p->x) > kMaxCoordinate || std::abs(p->y) > kMaxCoordinate)
      throw Error("triangle vertex (" + std::to_string(p->x) + ", " + std::to_string(p->y) + ") is beyond ±" +
                  std::to_string(kMaxCoordinate));
    if (!acceptable(*p))
      throw Error("triangle vertex color (" + std::to_string(p->color.x) + ", " + std::to_string(p->color.y) + ", " +
                  std::to_string(p->color.z) + ") is outside 0..255");
  }
  throw Error("unacceptable triangle");  // not reached: some vertex failed above
}

}  // namespace

void scan_convert_triangle(FrameBuffer& frame, const Vertex& a, const Vertex& b, const Vertex& c, ScanTrace* trace) {
  if (!acceptable(a) || !acceptable(b) || !acceptable(c)) [[unlikely]]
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

  const int y_first = std::max(v0.y, 0), y_last = std::min(v2.y, height - 1);
  EdgeWalk long_edge(v0, v2, y_first);
  std::uint8_t* const pixels = frame.row(0);
  const std::size_t stride = frame.row_bytes();
  const int width = frame.width();
  auto walk = [&](EdgeWalk& short_edge, int half, int y_begin, int y_end) {
    const EdgeWalk* const sides[2] = {&short_edge, &long_edge};  // picked by index: no branch
    const EdgeWalk& left = *sides[int(long_edge_left)];
    const EdgeWalk& right = *sides[int(!long_edge_left)];
    for (int y = y_begin; y <= y_end; ++y) {
      const i64 first = left.ceil_x(), last = right.floor_x();
      std::pair<int, int> drawn{0, -1};
      if (first <= last)  // the rest only for lines that hold a pixel center
        drawn = fill_clipped(pixels + std::size_t(y) * stride, width,
                             {first, last, left.lead(), distance(left, right), left.color(), right.color()});
      if (trace) record(trace, y, half, left.x(), right.x(), drawn);
      long_edge.next_line();
      short_edge.next_line();
    }
  };
  int y = y_first;
  if (y < v1.y) {  // scan lines y0 … y1−1: L01 and L02 (none when y0 = y1)
    EdgeWalk edge01(v0, v1, y);
    const int y_end = std::min(v1.y - 1, y_last);
    walk(edge01, 0, y, y_end);
    y = y_end + 1;
  }
  if (y <= y_last) {  // scan lines y1 … y2: L12 and L02 (one line when y1 = y2)
    EdgeWalk edge12(v1, v2, y);
    walk(edge12, 1, y, y_last);
  }
}

}  // namespace cglab::raster
