// A 4-wide BVH collapsed from the binary SAH tree (bvh.h): each node holds its four children's
// boxes in structure-of-arrays floats, so one node visit tests four boxes with 4-lane arithmetic
// and the tree is half as deep — fewer dependent memory fetches per ray, which is what dominates
// once the scene outgrows the caches (10^6 spheres). Leaves are kept inline in their parent lane.
#pragma once

#include <cstdint>
#include <vector>

#include "raytrace/bvh.h"

namespace cglab::raytrace {

struct alignas(64) WideNode {
  // Per lane: box lo and hi. An empty lane has lo = +inf, hi = −inf, which no ray can enter.
  float lo[3][4];
  float hi[3][4];
  std::uint32_t child[4];  // interior lane: index of a WideNode; leaf lane: first primitive slot
  std::uint32_t count[4];  // 0: interior lane (or empty); > 0: leaf with that many primitives
};

struct WideBvh {
  std::vector<WideNode> nodes;  // nodes[0] is the root
};

// Primitive slots are those of the binary tree (bvh.order).
WideBvh collapse_to_wide(const Bvh& bvh);

}  // namespace cglab::raytrace
