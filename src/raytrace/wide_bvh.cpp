// Collapsing the binary BVH into a wide one (see wide_bvh.h): each wide node takes a binary
// node's children and keeps opening the largest-area interior one until kWideLanes are gathered.
// A node's interior children are stored as one block (blocks in depth-first order), so that the
// siblings a ray visits after the nearest one lie near it in memory.
#include "raytrace/wide_bvh.h"

#include <cmath>

namespace cglab::raytrace {

namespace {

float node_area(const BvhNode& n) {
  const float x = n.hi[0] - n.lo[0], y = n.hi[1] - n.lo[1], z = n.hi[2] - n.lo[2];
  return x * y + y * z + z * x;
}

// Fills out.nodes[index] from the binary subtree at `binary`, then its children.
void collapse(const Bvh& bvh, std::uint32_t binary, std::uint32_t index, WideBvh& out) {
  std::uint32_t lanes[kWideLanes];
  int used = 0;
  const BvhNode& b = bvh.nodes[binary];
  if (b.count > 0) {
    lanes[used++] = binary;  // a leaf root: one leaf lane
  } else {
    lanes[used++] = b.first;
    lanes[used++] = b.first + 1;
    while (used < kWideLanes) {
      int best = -1;
      float best_area = -1;
      for (int k = 0; k < used; ++k) {
        const BvhNode& c = bvh.nodes[lanes[k]];
        if (c.count == 0 && node_area(c) > best_area) best_area = node_area(c), best = k;
      }
      if (best < 0) break;
      const std::uint32_t open = lanes[best];
      lanes[best] = bvh.nodes[open].first;
      lanes[used++] = bvh.nodes[open].first + 1;
    }
  }
  WideNode node{};
  for (int k = 0; k < kWideLanes; ++k) {
    for (int a = 0; a < 3; ++a) {
      node.lo[a][k] = INFINITY;
      node.hi[a][k] = -INFINITY;
    }
    node.child[k] = 0;
    node.meta[k] = 0;
  }
  auto next = static_cast<std::uint32_t>(out.nodes.size());
  const std::uint32_t block = next;
  for (int k = 0; k < used; ++k) {
    const BvhNode& c = bvh.nodes[lanes[k]];
    for (int a = 0; a < 3; ++a) {
      node.lo[a][k] = c.lo[a];
      node.hi[a][k] = c.hi[a];
    }
    if (c.count > 0) {
      node.child[k] = c.first;
      node.meta[k] = c.count;
    } else {
      node.child[k] = next++;
    }
  }
  out.nodes[index] = node;
  out.nodes.resize(next);  // the block of children, filled below (invalidates references)
  for (int k = 0, child = 0; k < used; ++k)
    if (bvh.nodes[lanes[k]].count == 0) collapse(bvh, lanes[k], block + static_cast<std::uint32_t>(child++), out);
}

}  // namespace

WideBvh collapse_to_wide(const Bvh& bvh) {
  WideBvh wide;
  if (bvh.nodes.empty()) return wide;
  wide.nodes.reserve(bvh.nodes.size() / 6 + 1);
  wide.nodes.resize(1);
  collapse(bvh, 0, 0, wide);
  return wide;
}

}  // namespace cglab::raytrace
