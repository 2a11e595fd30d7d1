// Binned SAH build (see bvh.h). Recursion is replaced by an explicit work list so that a
// degenerate input (a million coincident centroids) cannot overflow the stack.
#include "raytrace/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace cglab::raytrace {

namespace {

struct Bin {
  Box box;
  std::uint32_t count = 0;
};

float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -INFINITY);
  return f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, INFINITY);
  return f;
}

struct Task {
  std::uint32_t node, begin, end;
  int depth;
};

}  // namespace

Bvh build_bvh(const std::vector<Box>& boxes, const BvhBuildOptions& options) {
  Bvh bvh;
  const auto n = static_cast<std::uint32_t>(boxes.size());
  if (n == 0) return bvh;
  std::vector<Vec3d> centroids(n);
  for (std::uint32_t i = 0; i < n; ++i) centroids[i] = boxes[i].center();
  bvh.order.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) bvh.order[i] = i;
  bvh.nodes.reserve(2 * static_cast<std::size_t>(n));
  bvh.nodes.push_back({});
  // An unused slot after the root puts every sibling pair at an even index: with 64-byte-aligned
  // storage each pair shares one cache line.
  bvh.nodes.push_back({});
  const int bins = std::clamp(options.bins, 2, 64);
  std::vector<Task> work{{0, 0, n, 1}};
  std::vector<Bin> bin(static_cast<std::size_t>(bins));
  std::vector<double> right_area(static_cast<std::size_t>(bins));
  std::vector<std::uint32_t> right_count(static_cast<std::size_t>(bins));

  while (!work.empty()) {
    const Task task = work.back();
    work.pop_back();
    bvh.depth = std::max(bvh.depth, task.depth);
    Box box, cbox;
    for (std::uint32_t i = task.begin; i < task.end; ++i) {
      box.grow(boxes[bvh.order[i]]);
      cbox.grow(centroids[bvh.order[i]]);
    }
    BvhNode& node = bvh.nodes[task.node];
    for (int k = 0; k < 3; ++k) {
      // Pad by a relative hair beyond float rounding: the traversal's float ray differs from the
      // double ray by a relative 2^-24, and a box must never lose a primitive's silhouette to it.
      const double pad =
          1e-6 * std::max(std::abs(box.lo[static_cast<std::size_t>(k)]), std::abs(box.hi[static_cast<std::size_t>(k)]));
      node.lo[k] = round_down(box.lo[static_cast<std::size_t>(k)] - pad);
      node.hi[k] = round_up(box.hi[static_cast<std::size_t>(k)] + pad);
    }
    const std::uint32_t count = task.end - task.begin;
    auto make_leaf = [&] {
      node.first = task.begin;
      node.count = count;
    };
    if (count <= 1) {
      make_leaf();
      continue;
    }

    // Best split over the three axes.
    double best_cost = INFINITY;
    int best_axis = -1, best_split = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const auto a = static_cast<std::size_t>(axis);
      const double lo = cbox.lo[a], extent = cbox.hi[a] - cbox.lo[a];
      if (!(extent > 0)) continue;
      const double scale = bins / extent;
      for (auto& b : bin) b = Bin{};
      for (std::uint32_t i = task.begin; i < task.end; ++i) {
        const std::uint32_t p = bvh.order[i];
        const int k = std::min(bins - 1, static_cast<int>((centroids[p][a] - lo) * scale));
        bin[static_cast<std::size_t>(k)].box.grow(boxes[p]);
        ++bin[static_cast<std::size_t>(k)].count;
      }
      Box acc;
      std::uint32_t acc_count = 0;
      for (int k = bins - 1; k > 0; --k) {
        acc.grow(bin[static_cast<std::size_t>(k)].box);
        acc_count += bin[static_cast<std::size_t>(k)].count;
        right_area[static_cast<std::size_t>(k)] = acc.area();
        right_count[static_cast<std::size_t>(k)] = acc_count;
      }
      acc = Box{};
      acc_count = 0;
      for (int k = 0; k < bins - 1; ++k) {
        acc.grow(bin[static_cast<std::size_t>(k)].box);
        acc_count += bin[static_cast<std::size_t>(k)].count;
        const std::uint32_t rc = right_count[static_cast<std::size_t>(k + 1)];
        if (acc_count == 0 || rc == 0) continue;
        const double cost = acc.area() * acc_count + right_area[static_cast<std::size_t>(k + 1)] * rc;
        if (cost < best_cost) best_cost = cost, best_axis = axis, best_split = k;
      }
    }

    // Past a fixed depth, halve instead of following the SAH: it bounds the depth (and so the
    // traversal stacks) whatever the input, at log2(n) + kMaxSahDepth.
    constexpr int kMaxSahDepth = 48;
    if (task.depth >= kMaxSahDepth && count > static_cast<std::uint32_t>(options.max_leaf)) best_axis = -1;
    const double leaf_cost = box.area() * count;
    const double split_cost = options.traversal_cost * box.area() + best_cost;
    if (best_axis < 0 || (split_cost >= leaf_cost && count <= static_cast<std::uint32_t>(options.max_leaf))) {
      if (best_axis < 0 && count > static_cast<std::uint32_t>(options.max_leaf)) {
        // All centroids coincide: no spatial split helps, but leaves stay bounded, so halve.
        best_axis = 0;
        best_split = -1;
      } else {
        make_leaf();
        continue;
      }
    }

    std::uint32_t mid;
    if (best_split < 0) {
      mid = task.begin + count / 2;
    } else {
      const auto a = static_cast<std::size_t>(best_axis);
      const double lo = cbox.lo[a], scale = bins / (cbox.hi[a] - cbox.lo[a]);
      auto* first = bvh.order.data() + task.begin;
      auto* last = bvh.order.data() + task.end;
      mid = static_cast<std::uint32_t>(
          std::partition(first, last,
                         [&](std::uint32_t p) {
                           return std::min(bins - 1, static_cast<int>((centroids[p][a] - lo) * scale)) <= best_split;
                         }) -
          bvh.order.data());
      if (mid == task.begin || mid == task.end) mid = task.begin + count / 2;
    }
    const auto left = static_cast<std::uint32_t>(bvh.nodes.size());
    node.first = left;
    node.count = 0;
    bvh.nodes.push_back({});  // invalidates `node`
    bvh.nodes.push_back({});
    work.push_back({left + 1, mid, task.end, task.depth + 1});
    work.push_back({left, task.begin, mid, task.depth + 1});
  }
  return bvh;
}

}  // namespace cglab::raytrace
