// Collapsing the binary BVH into a wide one (see wide_bvh.h): each wide node takes a binary
// node's children and keeps opening the largest-area interior one until kWideLanes are gathered,
// then quantises the gathered boxes. A node's interior children are stored as one block (blocks
// in depth-first order), so that the siblings a ray visits after the nearest one lie near it in
// memory.
#include "raytrace/wide_bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cglab::raytrace {

namespace {

float node_area(const BvhNode& n) {
  const float x = n.hi[0] - n.lo[0], y = n.hi[1] - n.lo[1], z = n.hi[2] - n.lo[2];
  return x * y + y * z + z * x;
}

// The node's grid on one axis: origin the lowest child coordinate, the step the smallest power of
// two at which 255 steps reach the highest (at least 2^-120, which keeps a flat axis' step a
// normal float). Each child plane is rounded outward to the grid; the grid points are exact in
// double (a float plus a multiple of a power of two of at most 8 bits), so the rounding is exact.
void quantise_axis(const BvhNode* const* lanes, int used, int axis, WideNode& node) {
  float lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < used; ++k) lo = std::min(lo, lanes[k]->lo[axis]), hi = std::max(hi, lanes[k]->hi[axis]);
  const double extent = static_cast<double>(hi) - lo;
  int exponent = -120;
  // An infinite extent (a box reaching infinity) is left to the loop, which stops where 255 steps
  // overflow to infinity too: no out-of-range float-to-int conversion.
  if (extent > 0 && std::isfinite(extent))
    exponent = std::max(exponent, static_cast<int>(std::ceil(std::log2(extent / 255))));
  while (std::ldexp(255.0, exponent) < extent) ++exponent;  // log2's rounding
  const double step = std::ldexp(1.0, exponent);
  node.origin[axis] = lo;
  node.scale[axis] = static_cast<float>(step);
  for (int k = 0; k < used; ++k) {
    const double q_lo = std::floor((static_cast<double>(lanes[k]->lo[axis]) - lo) / step);
    const double q_hi = std::ceil((static_cast<double>(lanes[k]->hi[axis]) - lo) / step);
    // A plane at infinity on an infinite grid gives NaN: the lane then spans the whole node, which
    // can only cost box tests, never a hit.
    node.lo[axis][k] = static_cast<std::uint8_t>(std::isnan(q_lo) ? 0.0 : std::clamp(q_lo, 0.0, 255.0));
    node.hi[axis][k] = static_cast<std::uint8_t>(std::isnan(q_hi) ? 255.0 : std::clamp(q_hi, 0.0, 255.0));
  }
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
  const BvhNode* boxes[kWideLanes];
  for (int k = 0; k < used; ++k) boxes[k] = &bvh.nodes[lanes[k]];
  for (int a = 0; a < 3; ++a) quantise_axis(boxes, used, a, node);
  node.origin[3] = 0;
  node.scale[3] = 1;
  auto next = static_cast<std::uint32_t>(out.nodes.size());
  const std::uint32_t block = next;
  for (int k = 0; k < used; ++k) {
    const BvhNode& c = *boxes[k];
    node.valid = static_cast<std::uint8_t>(node.valid | (1u << k));
    if (c.count > 0) {
      if (c.count > WideNode::kCountMask)
        throw std::logic_error("collapse_to_wide: a leaf holds more than 63 primitives");
      node.child[k] = c.first;
      node.meta[k] = static_cast<std::uint8_t>(c.count);
    } else {
      node.child[k] = next++;
    }
  }
  out.nodes[index] = node;
  out.nodes.resize(next);  // the block of children, filled below (invalidates references)
  if (!out.boxes.empty()) {
    out.boxes.resize(next);
    WideBoxes& wide_boxes = out.boxes[index];
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < kWideLanes; ++k) {
        wide_boxes.lo[a][k] = k < used ? boxes[k]->lo[a] : INFINITY;
        wide_boxes.hi[a][k] = k < used ? boxes[k]->hi[a] : -INFINITY;
      }
  }
  for (int k = 0, child = 0; k < used; ++k)
    if (bvh.nodes[lanes[k]].count == 0) collapse(bvh, lanes[k], block + static_cast<std::uint32_t>(child++), out);
}

}  // namespace

WideBvh collapse_to_wide(const Bvh& bvh, bool float_boxes) {
  WideBvh wide;
  if (bvh.nodes.empty()) return wide;
  wide.nodes.reserve(bvh.nodes.size() / 6 + 1);
  wide.nodes.resize(1);
  if (float_boxes) wide.boxes.resize(1);
  collapse(bvh, 0, 0, wide);
  return wide;
}

}  // namespace cglab::raytrace
