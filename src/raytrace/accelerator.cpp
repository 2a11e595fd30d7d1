// BVH traversal and primitive dispatch (see accelerator.h). Traversal runs on a float copy of the
// ray against float boxes (padded at build time, bvh.cpp); primitive tests run in double.
#include "raytrace/accelerator.h"

#include <algorithm>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include "raytrace/primitives.h"

namespace cglab::raytrace {

namespace {

// The ray in float for box tests, with each axis' near box side chosen by the direction's sign
// (so no per-lane min/max, and an empty lane's inverted box can never be entered).
struct FloatRay {
  float origin[4];
  float inverse[4];
  bool negative[3];
  explicit FloatRay(const Ray& ray) {
    for (std::size_t k = 0; k < 3; ++k) {
      origin[k] = static_cast<float>(ray.origin[k]);
      const double d = ray.direction[k];
      // A zero component would give 0·∞ = NaN at a slab boundary; a huge finite inverse gives the
      // same answer as the limit without NaN.
      inverse[k] =
          std::abs(d) > 1e-30 ? static_cast<float>(1.0 / d) : std::copysign(1e30f, static_cast<float>(d) + 0.0f);
      negative[k] = inverse[k] < 0;
    }
    origin[3] = 0;
    inverse[3] = 1;
  }
};

// The lanes' entry distances. With AVX2 they stay in a register and a lane is read by a permute:
// storing the vector and loading one float back stalls on store forwarding (measured on Zen 5).
#if defined(__AVX2__) && defined(__FMA__)
struct NearDistances {
  __m256 v;
  float operator[](int k) const { return _mm256_cvtss_f32(_mm256_permutevar8x32_ps(v, _mm256_set1_epi32(k))); }
};
#else
struct NearDistances {
  float v[kWideLanes];
  float operator[](int k) const { return v[k]; }
};
#endif

// All lanes' slab tests; returns the lanes hit (bit k) and their entry distances. A plane at grid
// value q lies at distance (origin + q·scale − o)/d = q·(scale/d) + (origin − o)/d: one multiply-add
// per plane and lane after two per axis and node.
inline unsigned hit_lanes(const WideNode& n, const FloatRay& r, float t_max, NearDistances& t_near) {
  float a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = n.scale[k] * r.inverse[k];
    b[k] = (n.origin[k] - r.origin[k]) * r.inverse[k];
  }
#if defined(__AVX2__) && defined(__FMA__)
  __m256 t0 = _mm256_setzero_ps(), t1 = _mm256_set1_ps(t_max);
  for (int k = 0; k < 3; ++k) {
    const std::uint8_t* near_side = r.negative[k] ? n.hi[k] : n.lo[k];
    const std::uint8_t* far_side = r.negative[k] ? n.lo[k] : n.hi[k];
    const __m256 q_near =
        _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(near_side))));
    const __m256 q_far =
        _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(far_side))));
    const __m256 ak = _mm256_set1_ps(a[k]), bk = _mm256_set1_ps(b[k]);
    t0 = _mm256_max_ps(t0, _mm256_fmadd_ps(q_near, ak, bk));
    t1 = _mm256_min_ps(t1, _mm256_fmadd_ps(q_far, ak, bk));
  }
  t_near.v = t0;
  // Slack of a few float ulps (PBRT's 1 + 2γ₃) so a grazing ray never slips between slabs.
  const auto inside = static_cast<unsigned>(
      _mm256_movemask_ps(_mm256_cmp_ps(t0, _mm256_mul_ps(t1, _mm256_set1_ps(1.0000004f)), _CMP_LE_OQ)));
  return inside & n.valid;
#else
  unsigned mask = 0;
  for (int lane = 0; lane < kWideLanes; ++lane) {
    float t0 = 0, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      const float q_near = r.negative[k] ? n.hi[k][lane] : n.lo[k][lane];
      const float q_far = r.negative[k] ? n.lo[k][lane] : n.hi[k][lane];
      t0 = std::max(t0, q_near * a[k] + b[k]);
      t1 = std::min(t1, q_far * a[k] + b[k]);
    }
    t_near.v[lane] = t0;
    mask |= static_cast<unsigned>(t0 <= t1 * 1.0000004f) << lane;
  }
  return mask & n.valid;
#endif
}

// Depth is bounded (bvh.cpp halves past depth 48): log2(n) + 48 binary levels, at most seven
// pending lanes per wide level.
constexpr int kStackSize = 1024;

float float_bound(double t) {
  if (!(t < 3e38)) return 3e38f;
  return static_cast<float>(t) * 1.000001f;
}

}  // namespace

Accelerator::Accelerator(const Scene& scene, const BvhBuildOptions& options) : scene_(scene) {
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
#if defined(__AVX2__) && defined(__FMA__)
  // The SAH's unit is one primitive test. Four-wide, a sphere test costs about a third of a wide
  // node visit (measured: dense clouds of 10^3..10^6 spheres are fastest at 3, with leaves of 3-4
  // spheres instead of 1-2), so a tree of spheres alone weighs its node visits three times more.
  if (scene.triangles.empty() && scene.cones.empty()) capped.traversal_cost *= 3;
#endif
  bvh_ = build_bvh(boxes, capped);
  wide_ = collapse_to_wide(bvh_);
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
        sphere_source_.push_back(index);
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

#if defined(__AVX2__) && defined(__FMA__)
namespace {

// intersect_sphere on four spheres at once, operation for operation in the same order (no
// contraction, IEEE division and square root), so that each lane's roots are bit for bit the
// scalar ones. Reads four consecutive spheres (32 bytes each: centre, radius); `lanes` masks off
// those past a leaf's end.
struct SphereTest4 {
  __m256d ox, oy, oz, dx, dy, dz, a, lo;
  SphereTest4(const Ray& ray, double t_min)
      : ox(_mm256_set1_pd(ray.origin.x)),
        oy(_mm256_set1_pd(ray.origin.y)),
        oz(_mm256_set1_pd(ray.origin.z)),
        dx(_mm256_set1_pd(ray.direction.x)),
        dy(_mm256_set1_pd(ray.direction.y)),
        dz(_mm256_set1_pd(ray.direction.z)),
        a(_mm256_set1_pd(dot(ray.direction, ray.direction))),
        lo(_mm256_set1_pd(t_min)) {}

  // The lanes with a root in (t_min, t_max); t[k] is lane k's smaller such root.
  unsigned roots(const double* p, unsigned lanes, double t_max, double t[4]) const {
    const __m256d sign_bit = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
    const __m256d s0 = _mm256_loadu_pd(p), s1 = _mm256_loadu_pd(p + 4), s2 = _mm256_loadu_pd(p + 8),
                  s3 = _mm256_loadu_pd(p + 12);
    const __m256d u0 = _mm256_unpacklo_pd(s0, s1), u1 = _mm256_unpackhi_pd(s0, s1);  // x0 x1 z0 z1 / y0 y1 r0 r1
    const __m256d u2 = _mm256_unpacklo_pd(s2, s3), u3 = _mm256_unpackhi_pd(s2, s3);
    const __m256d cx = _mm256_permute2f128_pd(u0, u2, 0x20), cz = _mm256_permute2f128_pd(u0, u2, 0x31);
    const __m256d cy = _mm256_permute2f128_pd(u1, u3, 0x20), r = _mm256_permute2f128_pd(u1, u3, 0x31);
    const __m256d fx = _mm256_sub_pd(ox, cx), fy = _mm256_sub_pd(oy, cy), fz = _mm256_sub_pd(oz, cz);
    const __m256d fd =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(fx, dx), _mm256_mul_pd(fy, dy)), _mm256_mul_pd(fz, dz));
    const __m256d b = _mm256_xor_pd(fd, sign_bit);
    const __m256d ba = _mm256_div_pd(b, a);
    const __m256d lx = _mm256_add_pd(fx, _mm256_mul_pd(dx, ba)), ly = _mm256_add_pd(fy, _mm256_mul_pd(dy, ba)),
                  lz = _mm256_add_pd(fz, _mm256_mul_pd(dz, ba));
    const __m256d r2 = _mm256_mul_pd(r, r);
    const __m256d ll =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(lx, lx), _mm256_mul_pd(ly, ly)), _mm256_mul_pd(lz, lz));
    const __m256d disc = _mm256_sub_pd(r2, ll);
    // The scalar test returns early only for disc < 0 (a NaN goes on, and fails below).
    unsigned found = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(disc, zero, _CMP_NLT_UQ))) & lanes;
    if (!found) return 0;
    const __m256d ff =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(fx, fx), _mm256_mul_pd(fy, fy)), _mm256_mul_pd(fz, fz));
    const __m256d c = _mm256_sub_pd(ff, r2);
    const __m256d root = _mm256_sqrt_pd(_mm256_mul_pd(a, disc));
    const __m256d q = _mm256_add_pd(b, _mm256_or_pd(_mm256_andnot_pd(sign_bit, root), _mm256_and_pd(sign_bit, b)));
    const __m256d q_zero = _mm256_cmp_pd(q, zero, _CMP_EQ_OQ);
    const __m256d t0 = _mm256_blendv_pd(_mm256_div_pd(c, q), zero, q_zero);
    const __m256d t1 = _mm256_blendv_pd(_mm256_div_pd(q, a), zero, q_zero);
    const __m256d swap = _mm256_cmp_pd(t0, t1, _CMP_GT_OQ);
    const __m256d near = _mm256_blendv_pd(t0, t1, swap), far = _mm256_blendv_pd(t1, t0, swap);
    const __m256d hi = _mm256_set1_pd(t_max);
    const __m256d near_in = _mm256_and_pd(_mm256_cmp_pd(near, lo, _CMP_GT_OQ), _mm256_cmp_pd(near, hi, _CMP_LT_OQ));
    const __m256d far_in = _mm256_and_pd(_mm256_cmp_pd(far, lo, _CMP_GT_OQ), _mm256_cmp_pd(far, hi, _CMP_LT_OQ));
    found &= static_cast<unsigned>(_mm256_movemask_pd(_mm256_or_pd(near_in, far_in)));
    if (found) _mm256_storeu_pd(t, _mm256_blendv_pd(far, near, near_in));
    return found;
  }
};

unsigned first_lanes(std::uint32_t i, std::uint32_t end) { return (1u << std::min(4u, end - i)) - 1; }

}  // namespace

// The lanes are accepted in order against the running limit, exactly as the scalar loop would: a
// lane's root below the group's starting limit is the scalar's root if it is below the running one.
inline void Accelerator::leaf_spheres_closest(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min,
                                              double* limit, Hit* hit) const {
  const SphereTest4 test4(ray, t_min);
  for (std::uint32_t i = first; i < end; i += 4) {
    double t[4];
    for (unsigned found = test4.roots(&spheres_[i].center.x, first_lanes(i, end), *limit, t); found;
         found &= found - 1) {
      const int k = __builtin_ctz(found);
      if (t[k] < *limit) *limit = t[k], *hit = {t[k], ref(kSphere, i + static_cast<std::uint32_t>(k)), 0, 0};
    }
  }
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

inline void Accelerator::leaf_closest(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min,
                                      double* limit, Hit* hit) const {
  const std::uint32_t end = first + (meta & WideNode::kCountMask);
  double t, u, v;
  switch (meta >> WideNode::kTagShift) {
    case kSphereLeaf:
#if defined(__AVX2__) && defined(__FMA__)
      leaf_spheres_closest(first, end, ray, t_min, limit, hit);
#else
      for (std::uint32_t i = first; i < end; ++i)
        if (intersect_sphere(spheres_[i].center, spheres_[i].radius, ray, t_min, *limit, &t))
          *limit = t, *hit = {t, ref(kSphere, i), 0, 0};
#endif
      break;
    case kTriangleLeaf:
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
#if defined(__AVX2__) && defined(__FMA__)
      return leaf_spheres_occluded(first, end, ray, t_min, t_max);
#else
      for (std::uint32_t i = first; i < end; ++i)
        if (intersect_sphere(spheres_[i].center, spheres_[i].radius, ray, t_min, t_max, &t)) return true;
      return false;
#endif
    case kTriangleLeaf:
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

Hit Accelerator::closest(const Ray& ray, double t_min, double t_max) const {
  return closest_impl<false>(ray, t_min, t_max, nullptr);
}

Hit Accelerator::closest_counted(const Ray& ray, double t_min, double t_max, TraversalCounts* counts) const {
  return closest_impl<true>(ray, t_min, t_max, counts);
}

template <bool kCount>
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
      unsigned mask = hit_lanes(node, fray, float_bound(limit), t_near);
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
    for (unsigned mask = hit_lanes(node, fray, bound, t_near); mask; mask &= mask - 1) {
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

SurfacePoint Accelerator::surface(const Ray& ray, const Hit& hit) const {
  SurfacePoint s;
  const std::uint32_t index = hit.primitive & ((1u << kIndexBits) - 1);
  s.position = ray.at(hit.t);
  switch (hit.primitive >> kIndexBits) {
    case kSphere: {
      const SphereData& d = spheres_[index];
      const Sphere& src = scene_.spheres[sphere_source_[index]];
      const Vec3d n = normalize(s.position - d.center);
      // Project the point back onto the sphere: removes the error of o + t·d along the normal.
      s.position = d.center + n * d.radius;
      s.geometric_normal = s.shading_normal = n;
      s.object = src.object;
      s.material = src.material;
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
