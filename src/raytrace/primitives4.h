// Four-wide versions of primitives.h's sphere and triangle tests (AVX2, double precision), for the
// accelerator's leaves: each performs the scalar test's operations in the same order,
// without contraction (the library builds with -ffp-contract=off) and with IEEE division and square
// root, so each lane's t (and u, v) is bit for bit the scalar one and the same lanes are rejected.
// The AVX2 forms are compiled where the build has AVX2 and FMA (CGLAB_AVX2,
// src/raytrace/CMakeLists.txt); the same tests two lanes at a time (SphereTestByTwo,
// TriangleTestByTwo: 128-bit vectors, WebAssembly SIMD in the browser build, SSE2 natively, where
// tests compare them with the scalar ones) stand in for them in the page. CGLAB_WIDE_PRIMITIVES
// says whether the accelerator has four-wide tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/vector128.h"
#include "raytrace/ray.h"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define CGLAB_WIDE_PRIMITIVES 1
#elif defined(__wasm_simd128__)
#define CGLAB_WIDE_PRIMITIVES 1
#endif

namespace cglab::raytrace {

#if defined(__AVX2__) && defined(__FMA__)

// The ray's origin, direction and t_min in all four lanes.
struct RayLanes4 {
  __m256d ox, oy, oz, dx, dy, dz, lo;
  RayLanes4(const Ray& ray, double t_min)
      : ox(_mm256_set1_pd(ray.origin.x)),
        oy(_mm256_set1_pd(ray.origin.y)),
        oz(_mm256_set1_pd(ray.origin.z)),
        dx(_mm256_set1_pd(ray.direction.x)),
        dy(_mm256_set1_pd(ray.direction.y)),
        dz(_mm256_set1_pd(ray.direction.z)),
        lo(_mm256_set1_pd(t_min)) {}
};

// intersect_sphere on four spheres at once, operation for operation in the same order (no
// contraction, IEEE division and square root), so that each lane's roots are bit for bit the
// scalar ones. Reads four consecutive spheres (32 bytes each: centre, radius); `lanes` masks off
// those past a leaf's end.
struct SphereTest4 : RayLanes4 {
  __m256d a;
  SphereTest4(const Ray& ray, double t_min)
      : RayLanes4(ray, t_min), a(_mm256_set1_pd(dot(ray.direction, ray.direction))) {}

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

// intersect_triangle (Möller–Trumbore) on four triangles at once, likewise operation for
// operation: the same t, u, v bits and the same rejections (a NaN passes where the scalar's
// comparisons let it pass). `p` points at the first triangle's v0.x in the coordinate arrays.
struct TriangleTest4 : RayLanes4 {
  using RayLanes4::RayLanes4;

  static __m256d dot(__m256d ax, __m256d ay, __m256d az, __m256d bx, __m256d by, __m256d bz) {
    return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ax, bx), _mm256_mul_pd(ay, by)), _mm256_mul_pd(az, bz));
  }
  static __m256d cross_part(__m256d a1, __m256d b2, __m256d a2, __m256d b1) {  // a1·b2 − a2·b1
    return _mm256_sub_pd(_mm256_mul_pd(a1, b2), _mm256_mul_pd(a2, b1));
  }

  unsigned hits(const double* p, std::size_t stride, unsigned lanes, double t_max, double t[4], double u[4],
                double v[4]) const {
    auto at = [&](std::size_t c) { return _mm256_loadu_pd(p + c * stride); };
    const __m256d e1x = at(3), e1y = at(4), e1z = at(5), e2x = at(6), e2y = at(7), e2z = at(8);
    const __m256d zero = _mm256_setzero_pd(), sign_bit = _mm256_set1_pd(-0.0);
    const __m256d px = cross_part(dy, e2z, dz, e2y), py = cross_part(dz, e2x, dx, e2z),
                  pz = cross_part(dx, e2y, dy, e2x);
    const __m256d det = dot(e1x, e1y, e1z, px, py, pz);
    const __m256d sign =
        _mm256_blendv_pd(_mm256_set1_pd(-1.0), _mm256_set1_pd(1.0), _mm256_cmp_pd(det, zero, _CMP_GT_OQ));
    const __m256d size = _mm256_andnot_pd(sign_bit, det);
    const __m256d sx = _mm256_sub_pd(ox, at(0)), sy = _mm256_sub_pd(oy, at(1)), sz = _mm256_sub_pd(oz, at(2));
    const __m256d u_det = _mm256_mul_pd(dot(sx, sy, sz, px, py, pz), sign);
    __m256d miss =
        _mm256_or_pd(_mm256_cmp_pd(det, zero, _CMP_EQ_OQ),
                     _mm256_or_pd(_mm256_cmp_pd(u_det, zero, _CMP_LT_OQ), _mm256_cmp_pd(u_det, size, _CMP_GT_OQ)));
    unsigned found = ~static_cast<unsigned>(_mm256_movemask_pd(miss)) & lanes;
    if (!found) return 0;
    const __m256d qx = cross_part(sy, e1z, sz, e1y), qy = cross_part(sz, e1x, sx, e1z),
                  qz = cross_part(sx, e1y, sy, e1x);
    const __m256d v_det = _mm256_mul_pd(dot(dx, dy, dz, qx, qy, qz), sign);
    miss = _mm256_or_pd(_mm256_cmp_pd(v_det, zero, _CMP_LT_OQ),
                        _mm256_cmp_pd(_mm256_add_pd(u_det, v_det), size, _CMP_GT_OQ));
    found &= ~static_cast<unsigned>(_mm256_movemask_pd(miss));
    if (!found) return 0;
    const __m256d inv = _mm256_div_pd(_mm256_set1_pd(1.0), det);
    const __m256d tt = _mm256_mul_pd(dot(e2x, e2y, e2z, qx, qy, qz), inv);
    const __m256d in =
        _mm256_and_pd(_mm256_cmp_pd(tt, lo, _CMP_GT_OQ), _mm256_cmp_pd(tt, _mm256_set1_pd(t_max), _CMP_LT_OQ));
    found &= static_cast<unsigned>(_mm256_movemask_pd(in));
    if (found) {
      _mm256_storeu_pd(t, tt);
      _mm256_storeu_pd(u, _mm256_mul_pd(_mm256_mul_pd(u_det, sign), inv));
      _mm256_storeu_pd(v, _mm256_mul_pd(_mm256_mul_pd(v_det, sign), inv));
    }
    return found;
  }
};

#endif

// The portable four-wide tests: two pairs of lanes, each pair as the AVX2 forms do all four.
struct RayLanesByTwo {
  using Double2 = vector128::Double2;
  Double2 ox, oy, oz, dx, dy, dz, lo;
  RayLanesByTwo(const Ray& ray, double t_min)
      : ox(Double2{} + ray.origin.x),
        oy(Double2{} + ray.origin.y),
        oz(Double2{} + ray.origin.z),
        dx(Double2{} + ray.direction.x),
        dy(Double2{} + ray.direction.y),
        dz(Double2{} + ray.direction.z),
        lo(Double2{} + t_min) {}
  static Double2 dot(Double2 ax, Double2 ay, Double2 az, Double2 bx, Double2 by, Double2 bz) {
    return ax * bx + ay * by + az * bz;
  }
  // |v|, and v with the sign of s (std::abs, std::copysign), on the bits.
  static Double2 abs(Double2 v) {
    return reinterpret_cast<Double2>(reinterpret_cast<vector128::Long2>(v) & ~sign_bits());
  }
  static Double2 copysign(Double2 v, Double2 s) {
    return reinterpret_cast<Double2>((reinterpret_cast<vector128::Long2>(v) & ~sign_bits()) |
                                     (reinterpret_cast<vector128::Long2>(s) & sign_bits()));
  }
  static vector128::Long2 sign_bits() { return vector128::Long2{} + static_cast<std::int64_t>(UINT64_C(1) << 63); }
};

// SphereTest4::roots two lanes at a time: the same operations (intersect_sphere's) in the same order.
// Both tests are inlined into the leaf loops whatever clang judges of their size: a call in the page
// passes the ray's lanes and the results through the shadow stack in linear memory.
struct SphereTestByTwo : RayLanesByTwo {
  Double2 a;
  SphereTestByTwo(const Ray& ray, double t_min)
      : RayLanesByTwo(ray, t_min), a(Double2{} + cglab::dot(ray.direction, ray.direction)) {}

  [[gnu::always_inline]] unsigned roots(const double* p, unsigned lanes, double t_max, double t[4]) const {
    unsigned found_all = 0;
    for (int pair = 0; pair < 2; ++pair) {
      const unsigned pair_lanes = (lanes >> (2 * pair)) & 3u;
      if (!pair_lanes) continue;
      const double* s = p + 8 * pair;  // (x0 y0) (z0 r0) (x1 y1) (z1 r1)
      const Double2 s0 = vector128::load2(s), s1 = vector128::load2(s + 2), s2 = vector128::load2(s + 4),
                    s3 = vector128::load2(s + 6);
      const Double2 cx = __builtin_shufflevector(s0, s2, 0, 2), cy = __builtin_shufflevector(s0, s2, 1, 3);
      const Double2 cz = __builtin_shufflevector(s1, s3, 0, 2), r = __builtin_shufflevector(s1, s3, 1, 3);
      const Double2 fx = ox - cx, fy = oy - cy, fz = oz - cz;
      const Double2 b = -dot(fx, fy, fz, dx, dy, dz);
      const Double2 ba = b / a;
      const Double2 lx = fx + dx * ba, ly = fy + dy * ba, lz = fz + dz * ba;
      const Double2 r2 = r * r;
      const Double2 disc = r2 - dot(lx, ly, lz, lx, ly, lz);
      // The scalar test returns early only for disc < 0 (a NaN goes on, and fails below).
      unsigned found = vector128::lane_bits2(~(disc < 0.0)) & pair_lanes;
      if (!found) continue;
      const Double2 c = dot(fx, fy, fz, fx, fy, fz) - r2;
      const Double2 q = b + copysign(vector128::sqrt2(a * disc), b);
      const auto q_zero = q == 0.0;
      const Double2 zero{};
      const Double2 t0 = q_zero ? zero : c / q, t1 = q_zero ? zero : q / a;
      const auto swap = t0 > t1;
      const Double2 near = swap ? t1 : t0, far = swap ? t0 : t1;
      const auto near_in = (near > lo) & (near < t_max), far_in = (far > lo) & (far < t_max);
      found &= vector128::lane_bits2(near_in | far_in);
      if (found) vector128::store2(t + 2 * pair, near_in ? near : far);
      found_all |= found << (2 * pair);
    }
    return found_all;
  }
};

// TriangleTest4::hits two lanes at a time (intersect_triangle's operations in its order).
struct TriangleTestByTwo : RayLanesByTwo {
  using RayLanesByTwo::RayLanesByTwo;

  static Double2 cross_part(Double2 a1, Double2 b2, Double2 a2, Double2 b1) { return a1 * b2 - a2 * b1; }

  [[gnu::always_inline]] unsigned hits(const double* p, std::size_t stride, unsigned lanes, double t_max, double t[4],
                                       double u[4], double v[4]) const {
    unsigned found_all = 0;
    for (int pair = 0; pair < 2; ++pair) {
      const unsigned pair_lanes = (lanes >> (2 * pair)) & 3u;
      if (!pair_lanes) continue;
      auto at = [&](std::size_t c) { return vector128::load2(p + c * stride + 2 * pair); };
      const Double2 e1x = at(3), e1y = at(4), e1z = at(5), e2x = at(6), e2y = at(7), e2z = at(8);
      const Double2 px = cross_part(dy, e2z, dz, e2y), py = cross_part(dz, e2x, dx, e2z),
                    pz = cross_part(dx, e2y, dy, e2x);
      const Double2 det = dot(e1x, e1y, e1z, px, py, pz);
      const Double2 sign = det > 0.0 ? Double2{} + 1.0 : Double2{} - 1.0;
      const Double2 size = abs(det);
      const Double2 sx = ox - at(0), sy = oy - at(1), sz = oz - at(2);
      const Double2 u_det = dot(sx, sy, sz, px, py, pz) * sign;
      unsigned found = ~vector128::lane_bits2((det == 0.0) | (u_det < 0.0) | (u_det > size)) & pair_lanes;
      if (!found) continue;
      const Double2 qx = cross_part(sy, e1z, sz, e1y), qy = cross_part(sz, e1x, sx, e1z),
                    qz = cross_part(sx, e1y, sy, e1x);
      const Double2 v_det = dot(dx, dy, dz, qx, qy, qz) * sign;
      found &= ~vector128::lane_bits2((v_det < 0.0) | (u_det + v_det > size));
      if (!found) continue;
      const Double2 inv = 1.0 / det;
      const Double2 tt = dot(e2x, e2y, e2z, qx, qy, qz) * inv;
      found &= vector128::lane_bits2((tt > lo) & (tt < t_max));
      if (found) {
        vector128::store2(t + 2 * pair, tt);
        vector128::store2(u + 2 * pair, u_det * sign * inv);
        vector128::store2(v + 2 * pair, v_det * sign * inv);
      }
      found_all |= found << (2 * pair);
    }
    return found_all;
  }
};

#if !(defined(__AVX2__) && defined(__FMA__)) && defined(__wasm_simd128__)
using SphereTest4 = SphereTestByTwo;
using TriangleTest4 = TriangleTestByTwo;
#endif

}  // namespace cglab::raytrace
