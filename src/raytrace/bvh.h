// Bounding volume hierarchy built with the binned surface-area heuristic (Wald 2007: centroids
// binned on all three axes, the cheapest split by SAH, leaves when splitting costs more). Nodes
// hold single-precision boxes rounded outward, 32 bytes, siblings adjacent so that one 64-byte
// line holds both children tested at an interior node.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math/vec.h"

namespace cglab::raytrace {

struct Box {
  Vec3d lo{INFINITY, INFINITY, INFINITY};
  Vec3d hi{-INFINITY, -INFINITY, -INFINITY};
  void grow(const Vec3d& p) { lo = min(lo, p), hi = max(hi, p); }
  void grow(const Box& b) { lo = min(lo, b.lo), hi = max(hi, b.hi); }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  Vec3d center() const { return (lo + hi) * 0.5; }
  double area() const {
    if (empty()) return 0;
    const Vec3d e = hi - lo;
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
};

struct alignas(32) BvhNode {
  float lo[3];
  std::uint32_t first;  // leaf: first primitive slot; interior: index of the left child (right = first + 1)
  float hi[3];
  std::uint32_t count;  // leaf: number of primitives (> 0); interior: 0
};

struct Bvh {
  std::vector<BvhNode> nodes;        // nodes[0] is the root
  std::vector<std::uint32_t> order;  // slot → input primitive index
  int depth = 0;                     // longest root-to-leaf path
};

struct BvhBuildOptions {
  int bins = 32;
  int max_leaf = 8;             // leaves never hold more (unless all centroids coincide)
  double traversal_cost = 1.0;  // relative to one primitive test
  // The accelerator's wide tree keeps float lane boxes (WideBvh::boxes) and traverses on them up
  // to this many binary nodes, on the quantised boxes above it (accelerator.cpp says why).
  std::size_t float_boxes_up_to = std::size_t{1} << 23;
};

// Builds over the given primitive boxes. An empty input gives a tree with no nodes.
Bvh build_bvh(const std::vector<Box>& boxes, const BvhBuildOptions& options = {});

}  // namespace cglab::raytrace
