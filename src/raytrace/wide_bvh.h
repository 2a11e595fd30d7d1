// An 8-wide BVH collapsed from the binary SAH tree (bvh.h), with its child boxes quantised to
// 8 bits per plane on a per-node power-of-two grid (after Ylitie, Karras and Laine, "Efficient
// Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs", HPG 2017): a node is two cache
// lines instead of four, which is what counts once the scene outgrows the caches (10⁶ spheres),
// and the tree is a third as deep as the binary one — fewer dependent fetches per ray.
// Boxes are rounded outward, so a quantised box always contains the float box it stands for.
// Leaves are kept inline in their parent's lane; a node's interior children are stored next to
// each other.
#pragma once

#include <cstdint>
#include <vector>

#include "raytrace/bvh.h"
#include "raytrace/huge_page_allocator.h"

namespace cglab::raytrace {

constexpr int kWideLanes = 8;

struct alignas(128) WideNode {
  // Lane k's box on axis a is [origin[a] + lo[a][k]·scale[a], origin[a] + hi[a][k]·scale[a]].
  float origin[4];  // the node box's low corner (w unused)
  float scale[4];   // grid step per axis: a power of two, so that the grid points are exact
  std::uint8_t lo[3][kWideLanes];
  std::uint8_t hi[3][kWideLanes];
  std::uint32_t child[kWideLanes];  // interior lane: index of a WideNode; leaf lane: first primitive (see meta)
  std::uint8_t meta[kWideLanes];    // 0: interior lane (or empty); leaf: count (1–63) | tag << 6 (the user's)
  std::uint8_t valid = 0;           // bit k: lane k is in use

  static constexpr std::uint32_t kCountMask = 63;
  static constexpr int kTagShift = 6;
};

static_assert(sizeof(WideNode) == 128, "a wide node is two cache lines");

// A node's lane boxes uncompressed: the binary tree's float boxes (an unused lane: empty, inverted).
struct alignas(64) WideBoxes {
  float lo[3][kWideLanes];
  float hi[3][kWideLanes];
};

struct WideBvh {
  std::vector<WideNode, HugePageAllocator<WideNode>> nodes;  // nodes[0] is the root
  // Empty, or nodes' lane boxes in float (parallel to nodes): a tree small enough for the caches
  // is traversed on these, without decoding the quantised boxes on each visit.
  std::vector<WideBoxes, HugePageAllocator<WideBoxes>> boxes;
};

// Leaf lanes get child = the first primitive slot of the binary tree (bvh.order), tag 0. The
// binary tree's leaves must hold at most WideNode::kCountMask primitives (BvhBuildOptions::max_leaf).
// With float_boxes, also fills WideBvh::boxes.
WideBvh collapse_to_wide(const Bvh& bvh, bool float_boxes = false);

}  // namespace cglab::raytrace
