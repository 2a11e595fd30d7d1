// An 8-wide BVH collapsed from the binary SAH tree (bvh.h): each node holds up to eight
// children's boxes in structure-of-arrays floats, tested four lanes at a time (SSE), so the tree
// is a third as deep — fewer dependent memory fetches per ray, which is what dominates once the
// scene outgrows the caches (10^6 spheres). Leaves are kept inline in their parent's lane; a
// node's interior children are stored next to each other.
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
  std::uint32_t child[kWideLanes];  // interior lane: index of a WideNode; leaf lane: first primitive (see meta)
  std::uint32_t meta[kWideLanes];   // 0: interior lane (or empty); leaf: count (> 0, bits 0–27) | tag << 28 (the user's)

  static constexpr std::uint32_t kCountMask = (1u << 28) - 1;
  static constexpr int kTagShift = 28;
};

struct WideBvh {
  std::vector<WideNode> nodes;  // nodes[0] is the root
};

// Leaf lanes get child = the first primitive slot of the binary tree (bvh.order), tag 0.
WideBvh collapse_to_wide(const Bvh& bvh);

}  // namespace cglab::raytrace
