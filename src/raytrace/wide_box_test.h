// The box tests of a wide BVH node (wide_bvh.h) against one ray, all eight lanes at once (AVX2)
// or lane by lane: on the quantised boxes, or on the node's float boxes where the tree keeps them
// (WideBvh::boxes: no 8-bit decode on the visit's critical path). Both run on a float copy of
// the ray; each lane's box contains its float box, so neither ever misses a primitive.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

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

// The same test on the node's float boxes: t = (plane − o)/d as a subtraction and a multiply.
inline unsigned hit_lanes(const WideBoxes& boxes, const WideNode& n, const FloatRay& r, float t_max,
                          NearDistances& t_near) {
#if defined(__AVX2__) && defined(__FMA__)
  __m256 t0 = _mm256_setzero_ps(), t1 = _mm256_set1_ps(t_max);
  for (int k = 0; k < 3; ++k) {
    const __m256 near_side = _mm256_load_ps(r.negative[k] ? boxes.hi[k] : boxes.lo[k]);
    const __m256 far_side = _mm256_load_ps(r.negative[k] ? boxes.lo[k] : boxes.hi[k]);
    const __m256 ok = _mm256_set1_ps(r.origin[k]), ik = _mm256_set1_ps(r.inverse[k]);
    t0 = _mm256_max_ps(t0, _mm256_mul_ps(_mm256_sub_ps(near_side, ok), ik));
    t1 = _mm256_min_ps(t1, _mm256_mul_ps(_mm256_sub_ps(far_side, ok), ik));
  }
  t_near.v = t0;
  const auto inside = static_cast<unsigned>(
      _mm256_movemask_ps(_mm256_cmp_ps(t0, _mm256_mul_ps(t1, _mm256_set1_ps(1.0000004f)), _CMP_LE_OQ)));
  return inside & n.valid;
#else
  unsigned mask = 0;
  for (int lane = 0; lane < kWideLanes; ++lane) {
    float t0 = 0, t1 = t_max;
    for (int k = 0; k < 3; ++k) {
      const float near_side = r.negative[k] ? boxes.hi[k][lane] : boxes.lo[k][lane];
      const float far_side = r.negative[k] ? boxes.lo[k][lane] : boxes.hi[k][lane];
      t0 = std::max(t0, (near_side - r.origin[k]) * r.inverse[k]);
      t1 = std::min(t1, (far_side - r.origin[k]) * r.inverse[k]);
    }
    t_near.v[lane] = t0;
    mask |= static_cast<unsigned>(t0 <= t1 * 1.0000004f) << lane;
  }
  return mask & n.valid;
#endif
}

}  // namespace cglab::raytrace
