// The wide BVH traversed by packets of up to eight rays (accelerator.h's closest_packet and
// occluded_packet; ray_packet.h; docs/raytrace-scenes.md, "Ray packets"). A node's lanes are tested once
// for the whole packet, on its interval bounds; a leaf lane the packet enters is then tested per
// ray (the single-ray box test's arithmetic), and each ray that enters it runs the single-ray leaf
// tests (accelerator.cpp) against its own closest hit so far. A ray thus tests, in double, every
// primitive its own traversal would have tested that could hold its closest hit, and keeps the
// same closest one. Interior nodes are ordered and culled on the packet's bounds (an entry is
// skipped once it lies beyond every ray's closest hit). Packets whose rays' direction signs differ
// on some axis (their interval bounds would be unbounded) go ray by ray.
#include <algorithm>
#include <cmath>

#include "raytrace/accelerator.h"
#include "raytrace/ray_packet.h"

namespace cglab::raytrace {

namespace {

// A pending lane: a wide node (meta 0) or a leaf (WideNode::meta) with the rays that enter it.
struct PacketEntry {
  std::uint32_t child, meta;
  float t_near;   // lower bound over the packet's rays
  unsigned rays;  // leaf: the rays whose own box test entered it
};

// trace(first, lanes) for each packet of up to kPacketRays of `count` rays: `first` its first ray,
// `lanes` the lanes it uses.
template <typename Trace> void for_each_packet(int count, Trace&& trace) {
  for (int first = 0; first < count; first += kPacketRays) {
    const int n = std::min(kPacketRays, count - first);
    trace(first, (1u << n) - 1);
  }
}

}  // namespace

void Accelerator::closest_packet(const Ray* rays, int count, double t_min, double t_max, Hit* hits) const {
  for_each_packet(count, [&](int first, unsigned lanes) {
    if (wide_.boxes.empty()) return closest_packet_impl<false>(rays + first, lanes, t_min, t_max, hits + first);
    closest_packet_impl<true>(rays + first, lanes, t_min, t_max, hits + first);
  });
}

void Accelerator::occluded_packet(const Ray* rays, int count, double t_min, double t_max, bool* blocked) const {
  for_each_packet(count, [&](int first, unsigned lanes) {
    if (wide_.boxes.empty()) return occluded_packet_impl<false>(rays + first, lanes, t_min, t_max, blocked + first);
    occluded_packet_impl<true>(rays + first, lanes, t_min, t_max, blocked + first);
  });
}

template <bool kFloatBoxes>
void Accelerator::closest_packet_impl(const Ray* rays, unsigned lanes, double t_min, double t_max, Hit* hits) const {
  alignas(32) double limit[kPacketRays];
  alignas(32) float bound[kPacketRays];  // float_bound(limit[k]); −1 in an unused lane (never entered)
  float packet_bound = 0;                // the largest over the valid lanes
  for (int k = 0; k < kPacketRays; ++k) {
    bound[k] = -1;
    if (!((lanes >> k) & 1)) continue;
    hits[k] = Hit{};
    limit[k] = t_max;
    planes_closest(rays[k], t_min, &limit[k], &hits[k]);
    bound[k] = float_bound(limit[k]);
    packet_bound = std::max(packet_bound, bound[k]);
  }
  if (wide_.nodes.empty()) return;
  const RayPacket packet(rays, lanes);
  if (!packet.coherent) {
    for (unsigned m = lanes; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      hits[k] = closest(rays[k], t_min, t_max);
    }
    return;
  }
  PacketEntry stack[kStackSize];
  int top = 0;
  PacketEntry cur{0, 0, 0.0f, lanes};
  for (;;) {
    if (cur.meta != 0) {
      for (unsigned m = cur.rays; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        leaf_closest_call(cur.child, cur.meta, rays[k], t_min, &limit[k], &hits[k]);
        bound[k] = float_bound(limit[k]);
      }
      packet_bound = *std::max_element(bound, bound + kPacketRays);
    } else {
      const WideNode& node = wide_.nodes[cur.child];
      Floats8 t_near;
      unsigned mask = kFloatBoxes ? packet.enter_lanes(wide_.boxes[cur.child], node, packet_bound, t_near)
                                  : packet.enter_lanes(node, packet_bound, t_near);
      const Floats8 ray_bounds = Floats8::load(bound);
      // Each entered lane, nearest last: a leaf lane only with the rays that enter it.
      PacketEntry* first = stack + top;
      for (; mask; mask &= mask - 1) {
        const int k = __builtin_ctz(mask);
        PacketEntry entry{node.child[k], node.meta[k], t_near[k], lanes};
        if (entry.meta != 0) {
          entry.rays = kFloatBoxes ? packet.rays_entering(wide_.boxes[cur.child], k, ray_bounds)
                                   : packet.rays_entering(node, k, ray_bounds);
          if (entry.rays == 0) continue;
        }
        PacketEntry* slot = stack + top++;
        for (; slot > first && (slot - 1)->t_near < entry.t_near; --slot) *slot = *(slot - 1);
        *slot = entry;
      }
    }
    // Next: the nearest pending entry that some ray may still need.
    do {
      if (top == 0) return;
      cur = stack[--top];
    } while (cur.t_near > packet_bound);
  }
}

template <bool kFloatBoxes> void Accelerator::occluded_packet_impl(const Ray* rays, unsigned lanes, double t_min,
                                                                   double t_max, bool* blocked) const {
  unsigned open = 0;  // the rays not yet found occluded
  for (unsigned m = lanes; m; m &= m - 1) {
    const int k = __builtin_ctz(m);
    blocked[k] = planes_occluded(rays[k], t_min, t_max);
    if (!blocked[k]) open |= 1u << k;
  }
  if (wide_.nodes.empty() || open == 0) return;
  RayPacket packet(rays, open);
  if (!packet.coherent) {
    for (unsigned m = open; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      blocked[k] = occluded(rays[k], t_min, t_max);
    }
    return;
  }
  const float bound = float_bound(t_max);
  alignas(32) float bounds[kPacketRays];
  for (int k = 0; k < kPacketRays; ++k) bounds[k] = (open >> k) & 1 ? bound : -1.0f;
  const Floats8 ray_bounds = Floats8::load(bounds);
  // Segments that end closer together than they start (shadow rays to a light) are bounded
  // backwards, their interval distances then in [0, 1].
  const bool reversed = std::isfinite(t_max) && packet.reverse(rays, t_max);
  const float interval_bound = reversed ? float_bound(1.0) : bound;
  PacketEntry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0, 0.0f, open};
  while (top > 0) {
    const PacketEntry e = stack[--top];
    if (e.meta != 0) {
      const unsigned before = open;
      for (unsigned m = e.rays & open; m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        if (leaf_occluded_call(e.child, e.meta, rays[k], t_min, t_max)) {
          blocked[k] = true;
          open &= ~(1u << k);
        }
      }
      if (open == 0) return;
      if (open != before) packet.bound(open);  // some rays answered: the rest's bounds
      continue;
    }
    const WideNode& node = wide_.nodes[e.child];
    Floats8 t_near;
    unsigned mask = kFloatBoxes ? packet.enter_lanes(wide_.boxes[e.child], node, interval_bound, t_near)
                                : packet.enter_lanes(node, interval_bound, t_near);
    // In lane order: sorting by distance measured slower (an any-hit query needs no order).
    for (; mask; mask &= mask - 1) {
      const int k = __builtin_ctz(mask);
      PacketEntry entry{node.child[k], node.meta[k], t_near[k], open};
      if (entry.meta != 0) {
        entry.rays = (kFloatBoxes ? packet.rays_entering(wide_.boxes[e.child], k, ray_bounds)
                                  : packet.rays_entering(node, k, ray_bounds)) &
                     open;
        if (entry.rays == 0) continue;
      }
      stack[top++] = entry;
    }
  }
}

}  // namespace cglab::raytrace
