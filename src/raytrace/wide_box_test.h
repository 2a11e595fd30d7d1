// The box tests of a wide BVH node (wide_bvh.h) against one ray, all eight lanes at once (AVX2),
// four at a time (WebAssembly SIMD in the page; core/vector128.h) or lane by lane: on the quantised boxes, or on the
// node's float boxes where the tree keeps them (WideBvh::boxes: no 8-bit decode on the visit's critical path). Both run
// on a float copy of the ray; each lane's box contains its float box, so neither ever misses a primitive.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include "core/vector128.h"
#include "raytrace/ray.h"
#include "raytrace/wide_bvh.h"

namespace cglab::raytrace {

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

// The slab test over all lanes, given each lane's distance to a plane: planes(k, near) for axis k's
// near (or far) side, all lanes at once (AVX2). Returns the lanes entered before t_max (bit k,
// masked by valid) and their entry distances.
#if defined(__AVX2__) && defined(__FMA__)
template <typename Planes>
inline unsigned slab_lanes(const Planes& planes, float t_max, unsigned valid, NearDistances& t_near) {
  __m256 t0 = _mm256_setzero_ps(), t1 = _mm256_set1_ps(t_max);
  for (int k = 0; k < 3; ++k) {
    t0 = _mm256_max_ps(t0, planes(k, true));
    t1 = _mm256_min_ps(t1, planes(k, false));
  }
  t_near.v = t0;
  // Slack of a few float ulps (PBRT's 1 + 2γ₃) so a grazing ray never slips between slabs.
  const auto inside = static_cast<unsigned>(
      _mm256_movemask_ps(_mm256_cmp_ps(t0, _mm256_mul_ps(t1, _mm256_set1_ps(1.0000004f)), _CMP_LE_OQ)));
  return inside & valid;
}
#endif

// The same slab test lane by lane, planes(k, lane, near) (the portable form)...
template <typename Planes>
inline unsigned slab_lanes_scalar(const Planes& planes, float t_max, unsigned valid, float* t_near) {
  unsigned mask = 0;
  for (int lane = 0; lane < kWideLanes; ++lane) {
    float t0 = 0, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      t0 = std::max(t0, planes(k, lane, true));
      t1 = std::min(t1, planes(k, lane, false));
    }
    t_near[lane] = t0;
    mask |= static_cast<unsigned>(t0 <= t1 * 1.0000004f) << lane;
  }
  return mask & valid;
}

// ... and four lanes at a time, planes(k, half, near) for lanes 4·half to 4·half + 3 (WebAssembly
// SIMD128 in the page, SSE2 natively): the scalar form's operations in its order, so the same bits.
template <typename Planes>
inline unsigned slab_lanes_by_four(const Planes& planes, float t_max, unsigned valid, float* t_near) {
  using vector128::Float4;
  unsigned mask = 0;
  for (int half = 0; half < 2; ++half) {
    Float4 t0 = Float4{}, t1 = Float4{} + t_max;
    for (int k = 0; k < 3; ++k) {
      t0 = vector128::max_of(t0, planes(k, half, true));
      t1 = vector128::min_of(t1, planes(k, half, false));
    }
    vector128::store4(t_near + 4 * half, t0);
    mask |= vector128::lane_bits4(t0 <= t1 * 1.0000004f) << (4 * half);
  }
  return mask & valid;
}

// A quantised box's plane at grid value q lies at distance (origin + q·scale − o)/d =
// q·(scale/d) + (origin − o)/d: one multiply-add per plane and lane after two per axis and node.
struct QuantisedPlanes {
  float a[3], b[3];
  QuantisedPlanes(const WideNode& n, const FloatRay& r) {
    for (int k = 0; k < 3; ++k) {
      a[k] = n.scale[k] * r.inverse[k];
      b[k] = (n.origin[k] - r.origin[k]) * r.inverse[k];
    }
  }
};

inline unsigned hit_lanes_scalar(const WideNode& n, const FloatRay& r, float t_max, float* t_near) {
  const QuantisedPlanes p(n, r);
  const auto planes = [&](int k, int lane, bool near) {
    const float q = r.negative[k] == near ? n.hi[k][lane] : n.lo[k][lane];
    return q * p.a[k] + p.b[k];
  };
  return slab_lanes_scalar(planes, t_max, n.valid, t_near);
}

inline unsigned hit_lanes_by_four(const WideNode& n, const FloatRay& r, float t_max, float* t_near) {
  const QuantisedPlanes p(n, r);
  const auto planes = [&](int k, int half, bool near) {
    const std::uint8_t* side = r.negative[k] == near ? n.hi[k] : n.lo[k];
    return vector128::bytes_to_float4(side + 4 * half) * p.a[k] + p.b[k];
  };
  return slab_lanes_by_four(planes, t_max, n.valid, t_near);
}

// The float boxes: t = (plane − o)/d as a subtraction and a multiply.
inline unsigned hit_lanes_scalar(const WideBoxes& boxes, const WideNode& n, const FloatRay& r, float t_max,
                                 float* t_near) {
  const auto planes = [&](int k, int lane, bool near) {
    return ((r.negative[k] == near ? boxes.hi[k][lane] : boxes.lo[k][lane]) - r.origin[k]) * r.inverse[k];
  };
  return slab_lanes_scalar(planes, t_max, n.valid, t_near);
}

inline unsigned hit_lanes_by_four(const WideBoxes& boxes, const WideNode& n, const FloatRay& r, float t_max,
                                  float* t_near) {
  const auto planes = [&](int k, int half, bool near) {
    const float* side = r.negative[k] == near ? boxes.hi[k] : boxes.lo[k];
    return (vector128::load4(side + 4 * half) - r.origin[k]) * r.inverse[k];
  };
  return slab_lanes_by_four(planes, t_max, n.valid, t_near);
}

// The box tests the traversal runs: AVX2 natively where the build has it, four lanes at a time in
// the page (WebAssembly SIMD), else lane by lane.
inline unsigned hit_lanes(const WideNode& n, const FloatRay& r, float t_max, NearDistances& t_near) {
#if defined(__AVX2__) && defined(__FMA__)
  const QuantisedPlanes p(n, r);
  const auto planes = [&](int k, bool near) {
    const std::uint8_t* side = r.negative[k] == near ? n.hi[k] : n.lo[k];
    const __m256 q = _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(side))));
    return _mm256_fmadd_ps(q, _mm256_set1_ps(p.a[k]), _mm256_set1_ps(p.b[k]));
  };
  return slab_lanes(planes, t_max, n.valid, t_near);
#elif defined(__wasm_simd128__)
  return hit_lanes_by_four(n, r, t_max, t_near.v);
#else
  return hit_lanes_scalar(n, r, t_max, t_near.v);
#endif
}

inline unsigned hit_lanes(const WideBoxes& boxes, const WideNode& n, const FloatRay& r, float t_max,
                          NearDistances& t_near) {
#if defined(__AVX2__) && defined(__FMA__)
  const auto planes = [&](int k, bool near) {
    const __m256 side = _mm256_load_ps(r.negative[k] == near ? boxes.hi[k] : boxes.lo[k]);
    return _mm256_mul_ps(_mm256_sub_ps(side, _mm256_set1_ps(r.origin[k])), _mm256_set1_ps(r.inverse[k]));
  };
  return slab_lanes(planes, t_max, n.valid, t_near);
#elif defined(__wasm_simd128__)
  return hit_lanes_by_four(boxes, n, r, t_max, t_near.v);
#else
  return hit_lanes_scalar(boxes, n, r, t_max, t_near.v);
#endif
}

}  // namespace cglab::raytrace
