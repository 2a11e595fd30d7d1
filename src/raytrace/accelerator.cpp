// BVH traversal and primitive dispatch (see accelerator.h). Traversal runs on a float copy of the
// ray against float boxes (padded at build time, bvh.cpp); primitive tests run in double.
#include "raytrace/accelerator.h"

#include <algorithm>

#include "core/memory_budget.h"
#include "raytrace/primitives.h"
#include "raytrace/primitives4.h"
#include "raytrace/wide_box_test.h"

namespace cglab::raytrace {

Accelerator::Accelerator(const Scene& scene, const BvhBuildOptions& options) : scene_(scene) {
  const std::uint64_t primitives = scene.spheres.size() + scene.triangles.size() + scene.cones.size();
  check_memory(memory_product(primitives, kAcceleratorBytesPerPrimitive),
               "the acceleration structure of " + std::to_string(primitives) + " primitives");
  std::vector<Box> boxes;
  std::vector<std::uint32_t> input_refs;
  boxes.reserve(scene.spheres.size() + scene.triangles.size() + scene.cones.size());
  for (std::uint32_t i = 0; i < scene.spheres.size(); ++i) {
    const Sphere& s = scene.spheres[i];
    boxes.push_back({s.center - Vec3d(s.radius), s.center + Vec3d(s.radius)});
    input_refs.push_back(ref(kSphere, i));
  }
  for (std::uint32_t i = 0; i < scene.triangles.size(); ++i) {
    const Triangle& t = scene.triangles[i];
    if (!(length_squared(cross(t.v[1] - t.v[0], t.v[2] - t.v[0])) > 0)) continue;  // never hit
    Box b;
    for (const auto& v : t.v) b.grow(v);
    boxes.push_back(b);
    input_refs.push_back(ref(kTriangle, i));
  }
  for (std::uint32_t i = 0; i < scene.cones.size(); ++i) {
    const Cone& c = scene.cones[i];
    // The cone lies inside the union of the two end spheres' boxes (conservative, simple).
    Box b;
    b.grow(c.base - Vec3d(c.base_radius));
    b.grow(c.base + Vec3d(c.base_radius));
    b.grow(c.apex - Vec3d(c.apex_radius));
    b.grow(c.apex + Vec3d(c.apex_radius));
    boxes.push_back(b);
    input_refs.push_back(ref(kCone, i));
  }
  for (std::uint32_t i = 0; i < scene.planes.size(); ++i) planes_.push_back(i);

  // A wide node's lane counts a leaf in six bits.
  BvhBuildOptions capped = options;
  capped.max_leaf = std::clamp(options.max_leaf, 1, static_cast<int>(WideNode::kCountMask));
#if defined(CGLAB_WIDE_PRIMITIVES)
  // The SAH's unit is one primitive test. Four-wide, a sphere or triangle test costs about a third
  // of a wide node visit (measured: dense clouds of 10^3..10^6 spheres and the SPD triangle scenes
  // are fastest at 2-3, with leaves of 3-4 instead of 1-2), so a tree of spheres alone or of
  // triangles alone weighs its node visits three times more. (Mixed trees keep the unit weight:
  // bigger leaves there mix kinds, and a mixed leaf is tested one primitive at a time.)
  if (scene.cones.empty() && (scene.spheres.empty() || scene.triangles.empty())) capped.traversal_cost *= 3;
#endif
  bvh_ = build_bvh(boxes, capped);
  // Float lane boxes take the 8-bit decode off each visit's critical path, for 192 bytes more per
  // wide node. Measured (bench raytrace's rows, CPU time per ray): 9-17 % less on the SPD triangle scenes
  // and on 10^4 to 10^6 dense spheres (10^6: about 0.6 M binary nodes, 10 %), 10^3 within the
  // noise. Past the default limit (over 10^7 primitives, not measured) the compressed nodes alone
  // keep the footprint down.
  wide_ = collapse_to_wide(bvh_, bvh_.nodes.size() <= options.float_boxes_up_to);
  // Store the primitives in BVH order, so that a leaf's tests read consecutive memory.
  refs_.reserve(bvh_.order.size());
  for (std::uint32_t slot : bvh_.order) {
    const std::uint32_t r = input_refs[slot];
    const std::uint32_t index = r & ((1u << kIndexBits) - 1);
    switch (static_cast<Kind>(r >> kIndexBits)) {
      case kSphere: {
        const Sphere& s = scene.spheres[index];
        refs_.push_back(ref(kSphere, static_cast<std::uint32_t>(spheres_.size())));
        spheres_.push_back({s.center, s.radius});
        sphere_owner_.push_back({s.object, s.material});
        break;
      }
      case kTriangle: {
        const Triangle& t = scene.triangles[index];
        refs_.push_back(ref(kTriangle, static_cast<std::uint32_t>(triangles_.size())));
        triangles_.push_back({t.v[0], t.v[1] - t.v[0], t.v[2] - t.v[0], index});
        break;
      }
      case kCone: {
        const Cone& c = scene.cones[index];
        const Vec3d axis = c.apex - c.base;
        const double h = length(axis);
        refs_.push_back(ref(kCone, static_cast<std::uint32_t>(cones_.size())));
        cones_.push_back({c.base, axis / h, c.base_radius, h, (c.apex_radius - c.base_radius) / h, index});
        break;
      }
      case kPlane:
        break;
    }
  }
#if defined(CGLAB_WIDE_PRIMITIVES)
  // The triangles again, one array per coordinate of v0, e1, e2 (each padded by three for the
  // four-wide test's reads past a leaf's end).
  triangle_stride_ = triangles_.size() + 3;
  triangle_lanes_.assign(9 * triangle_stride_, 0.0);
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const TriangleData& d = triangles_[i];
    for (std::size_t a = 0; a < 3; ++a) {
      triangle_lanes_[a * triangle_stride_ + i] = d.v0[a];
      triangle_lanes_[(3 + a) * triangle_stride_ + i] = d.e1[a];
      triangle_lanes_[(6 + a) * triangle_stride_ + i] = d.e2[a];
    }
  }
#endif
  // Padding for the four-wide sphere test's reads past a leaf's end (never a hit: masked off).
  for (int k = 0; k < 3; ++k) spheres_.push_back({Vec3d(0), 0});
  tag_leaves();
}

// A leaf whose slots all hold one kind points at that kind's array: the kinds' arrays are filled
// in slot order, so the leaf's primitives are consecutive there too.
void Accelerator::tag_leaves() {
  for (WideNode& node : wide_.nodes)
    for (int k = 0; k < kWideLanes; ++k) {
      const std::uint32_t count = node.meta[k] & WideNode::kCountMask;
      if (count == 0) continue;
      const std::uint32_t first = node.child[k];
      const std::uint32_t kind = refs_[first] >> kIndexBits;
      bool uniform = true;
      for (std::uint32_t i = first + 1; i < first + count; ++i) uniform = uniform && (refs_[i] >> kIndexBits) == kind;
      if (!uniform) continue;  // stays kMixedLeaf over refs_
      const LeafTag tag = kind == kSphere ? kSphereLeaf : kind == kTriangle ? kTriangleLeaf : kConeLeaf;
      node.child[k] = refs_[first] & ((1u << kIndexBits) - 1);
      node.meta[k] = static_cast<std::uint8_t>(count | (static_cast<std::uint32_t>(tag) << WideNode::kTagShift));
    }
}

inline bool Accelerator::test(std::uint32_t primitive, const Ray& ray, double t_min, double t_max, Hit* hit) const {
  const std::uint32_t index = primitive & ((1u << kIndexBits) - 1);
  double t, u = 0, v = 0;
  bool found = false;
  switch (primitive >> kIndexBits) {
    case kSphere: {
      const SphereData& s = spheres_[index];
      found = intersect_sphere(s.center, s.radius, ray, t_min, t_max, &t);
      break;
    }
    case kTriangle: {
      const TriangleData& tr = triangles_[index];
      found = intersect_triangle(tr.v0, tr.e1, tr.e2, ray, t_min, t_max, &t, &u, &v);
      break;
    }
    case kCone: {
      const ConeData& c = cones_[index];
      found = intersect_cone(c.base, c.base_radius, c.axis, c.height, c.slope, ray, t_min, t_max, &t);
      break;
    }
    default: {
      const Plane& p = scene_.planes[index];
      found = intersect_plane(p.normal, p.offset, ray, t_min, t_max, &t);
      break;
    }
  }
  if (!found) return false;
  hit->t = t;
  hit->u = u;
  hit->v = v;
  hit->primitive = primitive;
  return true;
}

// The traversal's leaf steps. Clang leaves them out of line in the page, where every call then
// passes the ray and the running hit through the shadow stack in linear memory: they are inlined
// there (measured: 6.6·10⁶ → 7.1·10⁶ rays/s on primary-10k-spheres, one thread).
#if defined(__wasm__)
#define CGLAB_INLINE_IN_PAGE [[gnu::always_inline]] inline
#else
#define CGLAB_INLINE_IN_PAGE inline
#endif

#if defined(CGLAB_WIDE_PRIMITIVES)
namespace {

// Leaves of one or two primitives are tested one by one: the four-wide test costs more there
// (measured on the lab's small scenes and 10^3 spheres).
constexpr std::uint32_t kFourWideFrom = 3;

unsigned first_lanes(std::uint32_t i, std::uint32_t end) { return (1u << std::min(4u, end - i)) - 1; }

}  // namespace

// The lanes are accepted in order against the running limit, exactly as the scalar loop would: a
// lane's root below the group's starting limit is the scalar's root if it is below the running one.
CGLAB_INLINE_IN_PAGE void Accelerator::leaf_spheres_closest(std::uint32_t first, std::uint32_t end, const Ray& ray,
                                                            double t_min, double* limit, Hit* hit) const {
  const SphereTest4 test4(ray, t_min);
  for (std::uint32_t i = first; i < end; i += 4) {
    double t[4];
    for (unsigned found = test4.roots(&spheres_[i].center.x, first_lanes(i, end), *limit, t); found;
         found &= found - 1) {
      const int k = __builtin_ctz(found);
      if (t[k] < *limit) {
        *limit = t[k], *hit = {t[k], ref(kSphere, i + static_cast<std::uint32_t>(k)), 0, 0};
        prefetch_owner(i + static_cast<std::uint32_t>(k));
      }
    }
  }
}

CGLAB_INLINE_IN_PAGE void Accelerator::leaf_triangles_closest(std::uint32_t first, std::uint32_t end, const Ray& ray,
                                                              double t_min, double* limit, Hit* hit) const {
  const TriangleTest4 test4(ray, t_min);
  for (std::uint32_t i = first; i < end; i += 4) {
    double t[4], u[4], v[4];
    for (unsigned found = test4.hits(&triangle_lanes_[i], triangle_stride_, first_lanes(i, end), *limit, t, u, v);
         found; found &= found - 1) {
      const int k = __builtin_ctz(found);
      if (t[k] < *limit) *limit = t[k], *hit = {t[k], ref(kTriangle, i + static_cast<std::uint32_t>(k)), u[k], v[k]};
    }
  }
}

inline bool Accelerator::leaf_triangles_occluded(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min,
                                                 double t_max) const {
  const TriangleTest4 test4(ray, t_min);
  double t[4], u[4], v[4];
  for (std::uint32_t i = first; i < end; i += 4)
    if (test4.hits(&triangle_lanes_[i], triangle_stride_, first_lanes(i, end), t_max, t, u, v)) return true;
  return false;
}

inline bool Accelerator::leaf_spheres_occluded(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min,
                                               double t_max) const {
  const SphereTest4 test4(ray, t_min);
  double t[4];
  for (std::uint32_t i = first; i < end; i += 4)
    if (test4.roots(&spheres_[i].center.x, first_lanes(i, end), t_max, t)) return true;
  return false;
}
#endif

CGLAB_INLINE_IN_PAGE void Accelerator::leaf_closest(std::uint32_t first, std::uint32_t meta, const Ray& ray,
                                                    double t_min, double* limit, Hit* hit) const {
  const std::uint32_t end = first + (meta & WideNode::kCountMask);
  double t, u, v;
  switch (meta >> WideNode::kTagShift) {
    case kSphereLeaf:
#if defined(CGLAB_WIDE_PRIMITIVES)
      if (end - first >= kFourWideFrom) {
        leaf_spheres_closest(first, end, ray, t_min, limit, hit);
        break;
      }
#endif
      for (std::uint32_t i = first; i < end; ++i)
        if (intersect_sphere(spheres_[i].center, spheres_[i].radius, ray, t_min, *limit, &t)) {
          *limit = t, *hit = {t, ref(kSphere, i), 0, 0};
          prefetch_owner(i);
        }
      break;
    case kTriangleLeaf:
#if defined(CGLAB_WIDE_PRIMITIVES)
      if (end - first >= kFourWideFrom) {
        leaf_triangles_closest(first, end, ray, t_min, limit, hit);
        break;
      }
#endif
      for (std::uint32_t i = first; i < end; ++i) {
        const TriangleData& d = triangles_[i];
        if (intersect_triangle(d.v0, d.e1, d.e2, ray, t_min, *limit, &t, &u, &v))
          *limit = t, *hit = {t, ref(kTriangle, i), u, v};
      }
      break;
    case kConeLeaf:
      for (std::uint32_t i = first; i < end; ++i) {
        const ConeData& c = cones_[i];
        if (intersect_cone(c.base, c.base_radius, c.axis, c.height, c.slope, ray, t_min, *limit, &t))
          *limit = t, *hit = {t, ref(kCone, i), 0, 0};
      }
      break;
    default:
      for (std::uint32_t i = first; i < end; ++i)
        if (test(refs_[i], ray, t_min, *limit, hit)) *limit = hit->t;
      break;
  }
}

inline bool Accelerator::leaf_occluded(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min,
                                       double t_max) const {
  const std::uint32_t end = first + (meta & WideNode::kCountMask);
  double t, u, v;
  switch (meta >> WideNode::kTagShift) {
    case kSphereLeaf:
#if defined(CGLAB_WIDE_PRIMITIVES)
      if (end - first >= kFourWideFrom) return leaf_spheres_occluded(first, end, ray, t_min, t_max);
#endif
      for (std::uint32_t i = first; i < end; ++i)
        if (intersect_sphere(spheres_[i].center, spheres_[i].radius, ray, t_min, t_max, &t)) return true;
      return false;
    case kTriangleLeaf:
#if defined(CGLAB_WIDE_PRIMITIVES)
      if (end - first >= kFourWideFrom) return leaf_triangles_occluded(first, end, ray, t_min, t_max);
#endif
      for (std::uint32_t i = first; i < end; ++i)
        if (intersect_triangle(triangles_[i].v0, triangles_[i].e1, triangles_[i].e2, ray, t_min, t_max, &t, &u, &v))
          return true;
      return false;
    case kConeLeaf:
      for (std::uint32_t i = first; i < end; ++i) {
        const ConeData& c = cones_[i];
        if (intersect_cone(c.base, c.base_radius, c.axis, c.height, c.slope, ray, t_min, t_max, &t)) return true;
      }
      return false;
    default: {
      Hit hit;
      for (std::uint32_t i = first; i < end; ++i)
        if (test(refs_[i], ray, t_min, t_max, &hit)) return true;
      return false;
    }
  }
}

void Accelerator::leaf_closest_call(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min,
                                    double* limit, Hit* hit) const {
  leaf_closest(first, meta, ray, t_min, limit, hit);
}

bool Accelerator::leaf_occluded_call(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min,
                                     double t_max) const {
  return leaf_occluded(first, meta, ray, t_min, t_max);
}

void Accelerator::planes_closest(const Ray& ray, double t_min, double* limit, Hit* hit) const {
  for (std::uint32_t p : planes_)
    if (test(ref(kPlane, p), ray, t_min, *limit, hit)) *limit = hit->t;
}

bool Accelerator::planes_occluded(const Ray& ray, double t_min, double t_max) const {
  Hit hit;
  for (std::uint32_t p : planes_)
    if (test(ref(kPlane, p), ray, t_min, t_max, &hit)) return true;
  return false;
}

Hit Accelerator::closest(const Ray& ray, double t_min, double t_max) const {
  return wide_.boxes.empty() ? closest_impl<false, false>(ray, t_min, t_max, nullptr)
                             : closest_impl<false, true>(ray, t_min, t_max, nullptr);
}

Hit Accelerator::closest_counted(const Ray& ray, double t_min, double t_max, TraversalCounts* counts) const {
  return wide_.boxes.empty() ? closest_impl<true, false>(ray, t_min, t_max, counts)
                             : closest_impl<true, true>(ray, t_min, t_max, counts);
}

// The lanes of wide node `index` that the ray enters before t_max, on its float boxes or its
// quantised ones.
template <bool kFloatBoxes>
inline unsigned Accelerator::visit(std::uint32_t index, const FloatRay& ray, float t_max, NearDistances& t_near) const {
  if constexpr (kFloatBoxes) return hit_lanes(wide_.boxes[index], wide_.nodes[index], ray, t_max, t_near);
  return hit_lanes(wide_.nodes[index], ray, t_max, t_near);
}

template <bool kCount, bool kFloatBoxes>
Hit Accelerator::closest_impl(const Ray& ray, double t_min, double t_max, TraversalCounts* counts) const {
  Hit hit;
  double limit = t_max;
  for (std::uint32_t p : planes_)
    if (test(ref(kPlane, p), ray, t_min, limit, &hit)) limit = hit.t;
  if (wide_.nodes.empty()) return hit;
  const FloatRay fray(ray);
  StackEntry stack[kStackSize];
  int top = 0;
  // The entry being visited is held apart from the stack: a node's nearest child is taken next
  // without a push and a pop, and the one-lane and two-lane cases (most nodes) need no sorting.
  StackEntry cur{0, 0, 0.0f};
  for (;;) {
    if (cur.meta != 0) {
      if constexpr (kCount) counts->primitives += cur.meta & WideNode::kCountMask;
      leaf_closest(cur.child, cur.meta, ray, t_min, &limit, &hit);
    } else {
      if constexpr (kCount) ++counts->nodes;
      const WideNode& node = wide_.nodes[cur.child];
      NearDistances t_near;
      unsigned mask = visit<kFloatBoxes>(cur.child, fray, float_bound(limit), t_near);
      if (mask) {
        const int k0 = __builtin_ctz(mask);
        mask &= mask - 1;
        StackEntry a{node.child[k0], node.meta[k0], t_near[k0]};
        if (!mask) {
          cur = a;
          continue;
        }
        const int k1 = __builtin_ctz(mask);
        mask &= mask - 1;
        StackEntry b{node.child[k1], node.meta[k1], t_near[k1]};
        if (b.t_near < a.t_near) std::swap(a, b);
        if (!mask) {
          prefetch(b);
          stack[top++] = b;
          cur = a;
          continue;
        }
        // Three or more: push all, the farthest deepest, and take the nearest.
        StackEntry* first = stack + top;
        prefetch(b);
        stack[top++] = b;
        stack[top++] = a;
        for (; mask; mask &= mask - 1) {
          const int k = __builtin_ctz(mask);
          const StackEntry entry{node.child[k], node.meta[k], t_near[k]};
          prefetch(entry);
          StackEntry* slot = stack + top++;
          for (; slot > first && (slot - 1)->t_near < entry.t_near; --slot) *slot = *(slot - 1);
          *slot = entry;
        }
        cur = stack[--top];
        continue;
      }
    }
    // Next: the nearest pending entry not entered beyond the closest hit found since its push.
    const float bound = float_bound(limit);
    do {
      if (top == 0) return hit;
      cur = stack[--top];
    } while (cur.t_near > bound);
  }
}

bool Accelerator::occluded(const Ray& ray, double t_min, double t_max) const {
  return wide_.boxes.empty() ? occluded_impl<false>(ray, t_min, t_max) : occluded_impl<true>(ray, t_min, t_max);
}

template <bool kFloatBoxes> bool Accelerator::occluded_impl(const Ray& ray, double t_min, double t_max) const {
  Hit hit;
  for (std::uint32_t p : planes_)
    if (test(ref(kPlane, p), ray, t_min, t_max, &hit)) return true;
  if (wide_.nodes.empty()) return false;
  const FloatRay fray(ray);
  const float bound = float_bound(t_max);
  StackEntry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0, 0.0f};
  while (top > 0) {
    const StackEntry e = stack[--top];
    if (e.meta != 0) {
      if (leaf_occluded(e.child, e.meta, ray, t_min, t_max)) return true;
      continue;
    }
    const WideNode& node = wide_.nodes[e.child];
    NearDistances t_near;
    for (unsigned mask = visit<kFloatBoxes>(e.child, fray, bound, t_near); mask; mask &= mask - 1) {
      const int k = __builtin_ctz(mask);
      stack[top++] = {node.child[k], node.meta[k], t_near[k]};
    }
  }
  return false;
}

// Starts fetching what a pushed entry will read if it is popped: at 10⁶ primitives most of that
// is outside the caches, and the fetch then overlaps the nearer subtree's traversal.
inline void Accelerator::prefetch(const StackEntry& entry) const {
  if (entry.meta == 0) {
    const char* node = reinterpret_cast<const char*>(&wide_.nodes[entry.child]);
    __builtin_prefetch(node);
    __builtin_prefetch(node + 64);
  } else if ((entry.meta >> WideNode::kTagShift) == kSphereLeaf) {
    __builtin_prefetch(&spheres_[entry.child]);
  }
}

Hit Accelerator::closest_brute_force(const Ray& ray, double t_min, double t_max) const {
  Hit hit;
  double limit = t_max;
  for (std::uint32_t p : planes_)
    if (test(ref(kPlane, p), ray, t_min, limit, &hit)) limit = hit.t;
  for (std::uint32_t r : refs_)
    if (test(r, ray, t_min, limit, &hit)) limit = hit.t;
  return hit;
}

Accelerator::Owner Accelerator::owner(const Hit& hit) const {
  const std::uint32_t index = hit.primitive & ((1u << kIndexBits) - 1);
  switch (hit.primitive >> kIndexBits) {
    case kSphere:
      return sphere_owner_[index];
    case kTriangle: {
      const Triangle& src = scene_.triangles[triangles_[index].source];
      return {src.object, src.material};
    }
    case kCone: {
      const Cone& src = scene_.cones[cones_[index].source];
      return {src.object, src.material};
    }
    default: {
      const Plane& p = scene_.planes[index];
      return {p.object, p.material};
    }
  }
}

SurfacePoint Accelerator::surface(const Ray& ray, const Hit& hit) const {
  SurfacePoint s;
  const std::uint32_t index = hit.primitive & ((1u << kIndexBits) - 1);
  s.position = ray.at(hit.t);
  switch (hit.primitive >> kIndexBits) {
    case kSphere: {
      const SphereData& d = spheres_[index];
      const Owner& owner = sphere_owner_[index];
      const Vec3d n = normalize(s.position - d.center);
      // Project the point back onto the sphere: removes the error of o + t·d along the normal.
      s.position = d.center + n * d.radius;
      s.geometric_normal = s.shading_normal = n;
      s.object = owner.object;
      s.material = owner.material;
      break;
    }
    case kTriangle: {
      const TriangleData& d = triangles_[index];
      const Triangle& src = scene_.triangles[d.source];
      s.position = d.v0 + d.e1 * hit.u + d.e2 * hit.v;  // barycentric point lies exactly in the plane
      s.geometric_normal = normalize(cross(d.e1, d.e2));
      s.shading_normal = s.geometric_normal;
      if (src.smooth) {
        const Vec3d n = normalize(src.n[0] * (1 - hit.u - hit.v) + src.n[1] * hit.u + src.n[2] * hit.v);
        if (length_squared(n) > 0) s.shading_normal = n;
      }
      s.object = src.object;
      s.material = src.material;
      break;
    }
    case kCone: {
      const ConeData& d = cones_[index];
      const Cone& src = scene_.cones[d.source];
      s.geometric_normal = s.shading_normal = cone_normal(d.base, d.axis, d.slope, s.position);
      s.object = src.object;
      s.material = src.material;
      break;
    }
    default: {
      const Plane& p = scene_.planes[index];
      s.geometric_normal = s.shading_normal = p.normal;
      s.object = p.object;
      s.material = p.material;
      break;
    }
  }
  return s;
}

}  // namespace cglab::raytrace
