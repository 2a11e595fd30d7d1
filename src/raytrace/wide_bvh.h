// An 8-wide BVH collapsed from the binary SAH tree (bvh.h): each node holds up to eight
// children's boxes in structure-of-arrays floats, tested four lanes at a time (SSE), so the tree
// is a third as deep — fewer dependent memory fetches per ray, which is what dominates once the
// scene outgrows the caches (10^6 spheres). Leaves are kept inline in their parent's lane.
#pragma once

#include <cstdint>
#include <vector>

#include "raytrace/bvh.h"

namespace cglab::raytrace {

constexpr int kWideLanes = 8;

struct alignas(64) WideNode {
  // Per lane: box lo and hi. An empty lane has lo = +inf, hi = −inf, which no ray can enter.
  float lo[3][kWideLanes];
  float hi[3][kWideLanes];
  std::uint32_t child[kWideLanes];  // interior lane: index of a WideNode; leaf lane: first primitive slot
  std::uint32_t count[kWideLanes];  // 0: interior lane (or empty); > 0: leaf with that many primitives
};

struct WideBvh {
  std::vector<WideNode> nodes;  // nodes[0] is the root
};

// Primitive slots are those of the binary tree (bvh.order).
WideBvh collapse_to_wide(const Bvh& bvh);

}  // namespace cglab::raytrace
