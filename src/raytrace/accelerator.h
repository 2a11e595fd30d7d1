// The geometry a renderer queries: every bounded primitive (spheres, triangles, cones) in one
// binned-SAH BVH (traversed in its 8-wide form, wide_bvh.h, on float lane boxes where the tree keeps
// them, else on the quantised ones), the unbounded planes in a
// short list beside it (SPD-Readme.txt rule 11 allows such a split; a plane has no box).
// Closest-hit and any-hit (shadow) queries. The primitives are stored per kind in leaf order, and
// a leaf of one kind (nearly all) points straight at its first primitive's data: no index
// indirection between the node and the primitive (one dependent memory fetch less per leaf).
#pragma once

#include <cstdint>
#include <vector>

#include "raytrace/bvh.h"
#include "raytrace/ray.h"
#include "raytrace/scene.h"
#include "raytrace/wide_box_test.h"
#include "raytrace/wide_bvh.h"

namespace cglab::raytrace {

// What a hit means for shading.
struct SurfacePoint {
  Vec3d position;
  Vec3d geometric_normal;  // unit, outward (sphere/cone) or by vertex order (triangle) / given (plane)
  Vec3d shading_normal;    // unit; interpolated for smooth triangles
  std::uint32_t object = 0;
  std::uint32_t material = 0;
};

// Work per query, for the benchmark's per-ray breakdown: wide nodes whose lanes were tested, and
// primitive tests.
struct TraversalCounts {
  std::uint64_t nodes = 0, primitives = 0;
};

// What the build and the structure cost per primitive at most, for the memory budget
// (core/memory_budget.h): the boxes, references and centroids of the build, its bins and the BVH's
// nodes and packed primitive data.
constexpr std::uint64_t kAcceleratorBytesPerPrimitive = 320;

class Accelerator {
 public:
  explicit Accelerator(const Scene& scene, const BvhBuildOptions& options = {});

  // Closest hit with t in (t_min, t_max).
  Hit closest(const Ray& ray, double t_min = 0, double t_max = INFINITY) const;
  // closest(), counting its work into *counts.
  Hit closest_counted(const Ray& ray, double t_min, double t_max, TraversalCounts* counts) const;
  // True if anything lies on the ray with t in (t_min, t_max).
  bool occluded(const Ray& ray, double t_min, double t_max) const;
  // closest() and occluded() of `count` rays, traced as packets of up to kPacketRays (ray_packet.h,
  // packet_traversal.cpp): the same answers ray by ray (the same primitive tests in double; where
  // two primitives tie at the same t the one found first is kept, as closest() keeps the one it
  // finds first), for coherent rays — a tile's eye rays, its hits' shadow rays to one light —
  // at a fraction of the node visits.
  void closest_packet(const Ray* rays, int count, double t_min, double t_max, Hit* hits) const;
  void occluded_packet(const Ray* rays, int count, double t_min, double t_max, bool* blocked) const;
  // Whether packets pay here: not in a tree of one wide node (eight primitives or fewer, the
  // lab's example scenes), where every ray visits the same node and the leaves' tests are all the
  // work (measured: the lab's first pass took 3 ms more CPU time with packets).
  bool packets_pay() const { return wide_.nodes.size() >= 8; }
  SurfacePoint surface(const Ray& ray, const Hit& hit) const;
  // The object id and material of a hit: surface()'s, without the point and normals.
  struct Owner {
    std::uint32_t object, material;
  };
  Owner owner(const Hit& hit) const;

  // The same closest-hit answer by testing every primitive: the reference for tests.
  Hit closest_brute_force(const Ray& ray, double t_min = 0, double t_max = INFINITY) const;

  const Bvh& bvh() const { return bvh_; }
  std::size_t primitive_count() const { return refs_.size() + planes_.size(); }

 private:
  enum Kind : std::uint32_t { kSphere = 0, kTriangle = 1, kCone = 2, kPlane = 3 };
  static constexpr std::uint32_t kIndexBits = 30;
  static std::uint32_t ref(Kind kind, std::uint32_t index) {
    return (static_cast<std::uint32_t>(kind) << kIndexBits) | index;
  }

  struct SphereData {  // 32 bytes: two per cache line (the source index lives apart, used only on a hit)
    Vec3d center;
    double radius;
  };
  struct TriangleData {
    Vec3d v0, e1, e2;
    std::uint32_t source;
  };
  struct ConeData {
    Vec3d base, axis;
    double base_radius, height, slope;
    std::uint32_t source;
  };

  // Leaf tags in WideNode::meta: a leaf of one kind indexes that kind's array; a mixed one, refs_.
  enum LeafTag : std::uint32_t { kMixedLeaf = 0, kSphereLeaf = 1, kTriangleLeaf = 2, kConeLeaf = 3 };

  bool test(std::uint32_t primitive, const Ray& ray, double t_min, double t_max, Hit* hit) const;
  // Closest hit among a leaf's primitives in (t_min, *limit); lowers *limit.
  template <bool kCount, bool kFloatBoxes>
  Hit closest_impl(const Ray& ray, double t_min, double t_max, TraversalCounts* counts) const;
  template <bool kFloatBoxes> bool occluded_impl(const Ray& ray, double t_min, double t_max) const;
  template <bool kFloatBoxes>
  void closest_packet_impl(const Ray* rays, unsigned lanes, double t_min, double t_max, Hit* hits) const;
  template <bool kFloatBoxes>
  void occluded_packet_impl(const Ray* rays, unsigned lanes, double t_min, double t_max, bool* blocked) const;
  // leaf_closest and leaf_occluded called from the packet traversal's translation unit.
  void leaf_closest_call(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min, double* limit,
                         Hit* hit) const;
  bool leaf_occluded_call(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min, double t_max) const;
  // The planes' closest hit (before the tree's) and whether a plane occludes.
  void planes_closest(const Ray& ray, double t_min, double* limit, Hit* hit) const;
  bool planes_occluded(const Ray& ray, double t_min, double t_max) const;
  template <bool kFloatBoxes>
  unsigned visit(std::uint32_t index, const FloatRay& ray, float t_max, NearDistances& t_near) const;
  void leaf_closest(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min, double* limit,
                    Hit* hit) const;
  // The four-wide sphere leaf tests (AVX2 builds), the same answers as the scalar loops.
  void leaf_spheres_closest(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min, double* limit,
                            Hit* hit) const;
  void leaf_triangles_closest(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min, double* limit,
                              Hit* hit) const;
  bool leaf_triangles_occluded(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min,
                               double t_max) const;
  bool leaf_spheres_occluded(std::uint32_t first, std::uint32_t end, const Ray& ray, double t_min, double t_max) const;
  bool leaf_occluded(std::uint32_t first, std::uint32_t meta, const Ray& ray, double t_min, double t_max) const;
  void tag_leaves();
  // Depth is bounded (bvh.cpp halves past depth 48): log2(n) + 48 binary levels, at most seven
  // pending lanes per wide level.
  static constexpr int kStackSize = 1024;
  // A closest hit's distance so far as the box tests' float bound (a hair above it).
  static float float_bound(double t) {
    if (!(t < 3e38)) return 3e38f;
    return static_cast<float>(t) * 1.000001f;
  }
  struct StackEntry {
    std::uint32_t child, meta;  // meta 0: wide node `child`; else a leaf (WideNode::meta)
    float t_near;
  };
  void prefetch(const StackEntry& entry) const;
  // Starts fetching a sphere's owner as soon as it becomes the closest hit so far: shading reads
  // it next, and at 10⁶ spheres it is outside the caches (the rest of the traversal hides the fetch).
  void prefetch_owner(std::uint32_t sphere) const { __builtin_prefetch(&sphere_owner_[sphere]); }

  const Scene& scene_;
  Bvh bvh_;
  WideBvh wide_;
  std::vector<std::uint32_t> refs_;  // BVH slot order
  std::vector<SphereData, HugePageAllocator<SphereData>> spheres_;
  // Each sphere's object id and material, parallel to spheres_: what shading reads of a hit
  // sphere, without a second dependent fetch through the scene's spheres.
  std::vector<Owner, HugePageAllocator<Owner>> sphere_owner_;
  std::vector<TriangleData, HugePageAllocator<TriangleData>> triangles_;
  std::vector<ConeData, HugePageAllocator<ConeData>> cones_;
  // AVX2 builds: triangles_' v0, e1, e2 as nine coordinate arrays of triangle_stride_ each.
  std::vector<double, HugePageAllocator<double>> triangle_lanes_;
  std::size_t triangle_stride_ = 0;
  std::vector<std::uint32_t> planes_;  // indices into scene.planes
};

}  // namespace cglab::raytrace
