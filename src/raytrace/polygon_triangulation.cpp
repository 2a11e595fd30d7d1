// Polygon triangulation (see polygon_triangulation.h). The polygon is projected onto the coordinate
// plane its normal is most aligned with and made counter-clockwise. A polygon with no right turn
// (convex, checked in O(n)) is fanned. Any other is cut by ear clipping
// on a linked ring (an array ring, re-scanned whole per ear, took 78 s for 4000 vertices): only a
// non-convex vertex can lie inside a candidate ear, so only those are tested,
// found through a uniform grid over the polygon's box. The work is counted and bounded, so a
// pathological (self-overlapping) polygon is refused quickly instead of taking minutes.
#include "raytrace/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"

namespace cglab::raytrace {

Vec3d newell_normal(std::span<const Vec3d> v) {
  Vec3d n{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3d& a = v[i];
    const Vec3d& b = v[(i + 1) % v.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

namespace {

double orient(const Vec2d& a, const Vec2d& b, const Vec2d& c) { return cross(b - a, c - a); }

// Closed triangle test for a counter-clockwise triangle abc.
bool inside_or_on(const Vec2d& p, const Vec2d& a, const Vec2d& b, const Vec2d& c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

using Triangles = std::vector<std::array<int, 3>>;

// No right turn anywhere: convex, or (if the edge directions turn round more than once) a convex
// outline traced several times over. O(n).
bool turns_left_everywhere(const std::vector<Vec2d>& p, const std::vector<int>& ring) {
  const std::size_t m = ring.size();
  for (std::size_t i = 0; i < m; ++i)
    if (orient(p[static_cast<std::size_t>(ring[(i + m - 1) % m])], p[static_cast<std::size_t>(ring[i])],
               p[static_cast<std::size_t>(ring[(i + 1) % m])]) < 0)
      return false;
  return true;
}

// Ear clipping over a doubly linked ring. The non-convex vertices (the only ones that can lie
// inside an ear) are kept in a set, indexed by a uniform grid over the polygon's box; a vertex
// leaves them when it is clipped or turns convex, so tests see only live blockers.
class EarClipper {
 public:
  EarClipper(const std::vector<Vec2d>& p, const std::vector<int>& ring) : p_(p), ring_(ring), count_(ring.size()) {
    const std::size_t m = ring.size();
    next_.resize(m), prev_.resize(m), cell_of_.assign(m, 0), cell_slot_.assign(m, kNone), list_slot_.assign(m, kNone);
    for (std::size_t i = 0; i < m; ++i) next_[i] = (i + 1) % m, prev_[i] = (i + m - 1) % m;
    lo_ = hi_ = at(0);
    for (std::size_t i = 0; i < m; ++i)
      lo_ = {std::min(lo_.x, at(i).x), std::min(lo_.y, at(i).y)},
      hi_ = {std::max(hi_.x, at(i).x), std::max(hi_.y, at(i).y)};
    std::size_t reflex = 0;
    for (std::size_t i = 0; i < m; ++i) reflex += !convex(i);
    side_ = std::clamp<std::size_t>(static_cast<std::size_t>(std::sqrt(static_cast<double>(reflex))), 1, 1024);
    cells_.resize(side_ * side_);
    for (std::size_t i = 0; i < m; ++i)
      if (!convex(i)) add_blocker(i);
    // Bounded work (about a second at worst): a simple polygon needs a few ear tests per vertex,
    // each seeing the few blockers near it; beyond this it is pathological.
    budget_ = 512 * static_cast<double>(m) + 2e7;
  }

  Triangles run() {
    Triangles out;
    std::size_t ear = 0, failures = 0;
    while (count_ > 3) {
      if (!(budget_ > 0))
        throw Error("polygon of " + std::to_string(ring_.size()) +
                    " vertices is too complex to triangulate (does it overlap itself?)");
      budget_ -= 4;  // (the weights follow measured costs: a cell row's extent is 8, a blocker test 2)
      const std::size_t a = prev_[ear], c = next_[ear];
      const double o = orient(at(a), at(ear), at(c));
      // A spike (the ring doubles back on itself) is dropped without a triangle; a vertex on a
      // straight run is kept for a later triangle, so the result has no T-junctions.
      const bool spike = o == 0 && dot(at(ear) - at(a), at(c) - at(ear)) <= 0;
      if (!spike && (o <= 0 || blocked(a, ear, c))) {
        ear = c;
        if (++failures <= count_) continue;
        ear = most_convex(ear);  // no ear in a whole round (self-intersecting or rounding): cut anyway
      }
      const std::size_t pa = prev_[ear], nc = next_[ear];
      if (orient(at(pa), at(ear), at(nc)) > 0) out.push_back({ring_[pa], ring_[ear], ring_[nc]});
      remove(ear);
      failures = 0;
      // On past the next vertex, as mapbox's earcut does: going back to the neighbour would grow a
      // fan of ever longer slivers, each one's test seeing more of the polygon.
      ear = next_[nc];
    }
    const std::size_t b = ear, a = prev_[b], c = next_[b];
    if (orient(at(a), at(b), at(c)) > 0) out.push_back({ring_[a], ring_[b], ring_[c]});
    return out;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  const Vec2d& at(std::size_t i) const { return p_[static_cast<std::size_t>(ring_[i])]; }
  bool convex(std::size_t i) const { return orient(at(prev_[i]), at(i), at(next_[i])) > 0; }
  std::size_t cell(double v, double lo, double hi) const {
    if (!(hi > lo)) return 0;
    const double f = (v - lo) / (hi - lo) * static_cast<double>(side_);
    return std::min(side_ - 1, static_cast<std::size_t>(std::max(0.0, f)));
  }
  // Swap-remove of i from a list whose slots are recorded in `slot`.
  static void erase(std::vector<std::size_t>& list, std::vector<std::size_t>& slot, std::size_t i) {
    const std::size_t at = slot[i], last = list.back();
    list[at] = last, slot[last] = at;
    list.pop_back();
    slot[i] = kNone;
  }
  void add_blocker(std::size_t i) {
    auto& list = cells_[cell_of_[i] = cell(at(i).y, lo_.y, hi_.y) * side_ + cell(at(i).x, lo_.x, hi_.x)];
    cell_slot_[i] = list.size(), list.push_back(i);
    list_slot_[i] = blockers_.size(), blockers_.push_back(i);
  }
  void remove_blocker(std::size_t i) {
    erase(cells_[cell_of_[i]], cell_slot_, i);
    erase(blockers_, list_slot_, i);
  }
  void remove(std::size_t i) {
    const std::size_t a = prev_[i], c = next_[i];
    next_[a] = c, prev_[c] = a, --count_;
    if (list_slot_[i] != kNone) remove_blocker(i);
    for (std::size_t k : {a, c}) {
      const bool is_blocker = list_slot_[k] != kNone, now_convex = convex(k);
      if (is_blocker && now_convex)
        remove_blocker(k);
      else if (!is_blocker && !now_convex)
        add_blocker(k);
    }
  }
  bool blocks(std::size_t q, std::size_t a, std::size_t b, std::size_t c) const {
    if (q == a || q == b || q == c) return false;
    const Vec2d &pq = at(q), &pa = at(a), &pb = at(b), &pc = at(c);
    if (pq == pa || pq == pb || pq == pc) return false;
    return inside_or_on(pq, pa, pb, pc);
  }
  // Is a non-convex vertex other than the ear's own inside the (counter-clockwise) ear abc?
  bool blocked(std::size_t a, std::size_t b, std::size_t c) {
    if (blockers_.empty()) return false;
    const Vec2d &pa = at(a), &pb = at(b), &pc = at(c);
    const std::size_t x0 = cell(std::min({pa.x, pb.x, pc.x}), lo_.x, hi_.x),
                      x1 = cell(std::max({pa.x, pb.x, pc.x}), lo_.x, hi_.x);
    const std::size_t y0 = cell(std::min({pa.y, pb.y, pc.y}), lo_.y, hi_.y),
                      y1 = cell(std::max({pa.y, pb.y, pc.y}), lo_.y, hi_.y);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > blockers_.size()) {  // a big ear: fewer blockers than cells
      budget_ -= 2 * static_cast<double>(blockers_.size());
      for (std::size_t q : blockers_)
        if (blocks(q, a, b, c)) return true;
      return false;
    }
    // Row by row of cells, only across the triangle's extent within that row (plus a cell each
    // side for rounding): a long thin ear visits a strip of cells, not its whole bounding box.
    const double row_height = (hi_.y - lo_.y) / static_cast<double>(side_);
    for (std::size_t y = y0; y <= y1; ++y) {
      const double band_lo = lo_.y + (static_cast<double>(y) - 0.01) * row_height,
                   band_hi = lo_.y + (static_cast<double>(y) + 1.01) * row_height;
      double x_lo = INFINITY, x_hi = -INFINITY;
      const Vec2d* corner[3] = {&pa, &pb, &pc};
      for (int k = 0; k < 3; ++k) {
        const Vec2d &P = *corner[k], &Q = *corner[(k + 1) % 3];
        if (P.y >= band_lo && P.y <= band_hi) x_lo = std::min(x_lo, P.x), x_hi = std::max(x_hi, P.x);
        for (const double edge_y : {band_lo, band_hi})
          if ((P.y - edge_y) * (Q.y - edge_y) < 0) {
            const double x = P.x + (edge_y - P.y) * (Q.x - P.x) / (Q.y - P.y);
            x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
          }
      }
      std::size_t from = x0, to = x1;
      if (x_lo <= x_hi)
        from = std::max(x0, cell(x_lo, lo_.x, hi_.x) - std::min<std::size_t>(1, cell(x_lo, lo_.x, hi_.x))),
        to = std::min(x1, cell(x_hi, lo_.x, hi_.x) + 1);
      budget_ -= 8;
      for (std::size_t x = from; x <= to; ++x) {
        const auto& list = cells_[y * side_ + x];
        budget_ -= 1 + 2 * static_cast<double>(list.size());
        for (std::size_t q : list)
          if (blocks(q, a, b, c)) return true;
      }
    }
    return false;
  }
  std::size_t most_convex(std::size_t start) {
    std::size_t best = start, i = start;
    double best_orient = -INFINITY;
    for (std::size_t k = 0; k < count_; ++k, i = next_[i]) {
      const double o = orient(at(prev_[i]), at(i), at(next_[i]));
      if (o > best_orient) best_orient = o, best = i;
    }
    budget_ -= 2 * static_cast<double>(count_);
    return best;
  }
  const std::vector<Vec2d>& p_;
  const std::vector<int>& ring_;
  std::size_t count_;
  std::vector<std::size_t> next_, prev_;
  std::vector<std::size_t> cell_of_, cell_slot_, list_slot_;
  std::vector<std::size_t> blockers_;  // the live non-convex vertices
  Vec2d lo_, hi_;
  std::size_t side_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
  double budget_ = 0;
};

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(std::span<const Vec3d> vertices) {
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(vertices.size());
  if (n < 3) return out;
  const Vec3d normal = newell_normal(vertices);
  if (!(length_squared(normal) > 0)) return out;
  if (n == 3) return {{0, 1, 2}};

  // Project by dropping the dominant axis, keeping the orientation so that the polygon's own
  // winding (counter-clockwise about its normal) stays counter-clockwise in 2D.
  const Vec3d an{std::abs(normal.x), std::abs(normal.y), std::abs(normal.z)};
  const int drop = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
  const int u = (drop + 1) % 3, w = (drop + 2) % 3;
  const bool flip = normal[static_cast<std::size_t>(drop)] < 0;
  std::vector<Vec2d> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3d& q = vertices[static_cast<std::size_t>(i)];
    p[static_cast<std::size_t>(i)] = {q[static_cast<std::size_t>(u)],
                                      flip ? -q[static_cast<std::size_t>(w)] : q[static_cast<std::size_t>(w)]};
  }

  // Remaining polygon as a list of vertex indices, without consecutive duplicates.
  std::vector<int> ring;
  for (int i = 0; i < n; ++i)
    if (ring.empty() || !(p[static_cast<std::size_t>(ring.back())] == p[static_cast<std::size_t>(i)]))
      ring.push_back(i);
  while (ring.size() > 1 && p[static_cast<std::size_t>(ring.front())] == p[static_cast<std::size_t>(ring.back())])
    ring.pop_back();
  if (ring.size() < 3) return out;

  if (turns_left_everywhere(p, ring)) {
    // The fan from the last vertex: the triangles the ear clipper cut from a convex polygon
    // before (so the SPD scenes render exactly as they did), zero-area ones left out. A polygon
    // that turns left everywhere but winds more than once (a circle traced twice) is fanned too:
    // it then covers its disc as often as it winds, as its shoelace area says.
    const std::size_t m = ring.size();
    const Vec2d& apex = p[static_cast<std::size_t>(ring[m - 1])];
    for (std::size_t i = 0; i + 2 < m; ++i) {
      const int b = ring[i], c = ring[i + 1];
      if (orient(apex, p[static_cast<std::size_t>(b)], p[static_cast<std::size_t>(c)]) > 0)
        out.push_back({ring[m - 1], b, c});
    }
    return out;
  }
  return EarClipper(p, ring).run();
}

}  // namespace cglab::raytrace
