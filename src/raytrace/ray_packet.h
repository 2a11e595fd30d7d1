// Packets of up to eight rays for the wide BVH's coherent queries (accelerator.h's closest_packet
// and occluded_packet; docs/raytrace-scenes.md, "Ray packets"): the rays' float copies side by side, one
// ray per lane, and the packet's bounds — the interval of its origins and of its inverse directions
// on each axis — with which one test of a node's eight lane boxes stands for all the rays
// (interval arithmetic: a conservative frustum test, after Wald, Boulos and Shirley, "Ray Tracing
// Deformable Scenes Using Dynamic Bounding Volume Hierarchies", 2007). Each lane's box is also
// tested per ray, with the single-ray test's arithmetic (wide_box_test.h), before a leaf is opened.
// Eight float lanes at once with AVX2; otherwise plain loops over the lanes, which the compiler
// vectorises (the browser build's -msimd128: two 128-bit operations per step).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

#include "raytrace/ray.h"
#include "raytrace/wide_box_test.h"
#include "raytrace/wide_bvh.h"

namespace cglab::raytrace {

constexpr int kPacketRays = 8;

// Eight floats: a lane per child box of a node, or per ray of a packet.
struct Floats8 {
#if defined(__AVX2__) && defined(__FMA__)
  __m256 v;
  static Floats8 all(float x) { return {_mm256_set1_ps(x)}; }
  static Floats8 load(const float* p) { return {_mm256_load_ps(p)}; }
  friend Floats8 operator+(Floats8 a, Floats8 b) { return {_mm256_add_ps(a.v, b.v)}; }
  friend Floats8 operator-(Floats8 a, Floats8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
  friend Floats8 operator*(Floats8 a, Floats8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
  friend Floats8 min(Floats8 a, Floats8 b) { return {_mm256_min_ps(a.v, b.v)}; }
  friend Floats8 max(Floats8 a, Floats8 b) { return {_mm256_max_ps(a.v, b.v)}; }
  // q·a + b, fused as the single-ray test of the quantised boxes fuses it.
  friend Floats8 multiply_add(Floats8 q, Floats8 a, Floats8 b) { return {_mm256_fmadd_ps(q.v, a.v, b.v)}; }
  // Bit k: lane k of a ≤ lane k of b (false where either is NaN).
  friend unsigned less_equal(Floats8 a, Floats8 b) {
    return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)));
  }
  float operator[](int k) const { return _mm256_cvtss_f32(_mm256_permutevar8x32_ps(v, _mm256_set1_epi32(k))); }
  void store(float* p) const { _mm256_store_ps(p, v); }
#else
  alignas(16) float v[kWideLanes];
  template <typename F> static Floats8 each(F&& f) {
    Floats8 r;
    for (int k = 0; k < kWideLanes; ++k) r.v[k] = f(k);
    return r;
  }
  static Floats8 all(float x) {
    return each([x](int) { return x; });
  }
  static Floats8 load(const float* p) {
    return each([p](int k) { return p[k]; });
  }
  friend Floats8 operator+(Floats8 a, Floats8 b) {
    return each([&](int k) { return a.v[k] + b.v[k]; });
  }
  friend Floats8 operator-(Floats8 a, Floats8 b) {
    return each([&](int k) { return a.v[k] - b.v[k]; });
  }
  friend Floats8 operator*(Floats8 a, Floats8 b) {
    return each([&](int k) { return a.v[k] * b.v[k]; });
  }
  friend Floats8 min(Floats8 a, Floats8 b) {
    return each([&](int k) { return std::min(a.v[k], b.v[k]); });
  }
  friend Floats8 max(Floats8 a, Floats8 b) {
    return each([&](int k) { return std::max(a.v[k], b.v[k]); });
  }
  // Not fused (the library builds with -ffp-contract=off), as the portable single-ray test.
  friend Floats8 multiply_add(Floats8 q, Floats8 a, Floats8 b) { return q * a + b; }
  friend unsigned less_equal(Floats8 a, Floats8 b) {
    unsigned mask = 0;
    for (int k = 0; k < kWideLanes; ++k) mask |= static_cast<unsigned>(a.v[k] <= b.v[k]) << k;
    return mask;
  }
  float operator[](int k) const { return v[k]; }
  void store(float* p) const { std::copy(v, v + kWideLanes, p); }
#endif
};

// The slab test's slack (wide_box_test.h): a few float ulps, so a grazing ray never slips between slabs.
constexpr float kSlabSlack = 1.0000004f;
// The packet's interval test rounds differently from each ray's own test (a quantised box's
// planes are decoded first): more slack, as the interval test only culls.
constexpr float kIntervalSlack = 1.00001f;

// Up to kPacketRays rays: lane k holds rays[k]'s float copy (FloatRay's values); `valid` marks
// the lanes in use.
struct RayPacket {
  alignas(32) float origin[3][kPacketRays];
  alignas(32) float inverse[3][kPacketRays];
  unsigned valid = 0;
  // True when every valid ray's direction has the same sign as the first's on every axis (as
  // FloatRay classes it): only then are the interval bounds below finite and the packet tested as
  // one; else the rays go one by one.
  bool coherent = true;
  bool negative[3] = {false, false, false};
  // The signs the interval test picks near and far planes by: the rays' own (negative), or their
  // opposite where the bounds are those of the reversed segments (reverse()).
  bool interval_negative[3] = {false, false, false};
  // The bounds over the valid lanes, per axis: the origins' extremes that give the nearest entry
  // and the farthest exit (entry: the largest origin for a positive direction, the smallest for a
  // negative one; exit the other), and the inverse directions' range.
  float entry_origin[3], exit_origin[3], inverse_lo[3], inverse_hi[3];

  RayPacket(const Ray* rays, unsigned lanes) : valid(lanes) {
    const int first = __builtin_ctz(lanes);
    for (int k = 0; k < kPacketRays; ++k) {
      const FloatRay f(rays[(lanes >> k) & 1 ? k : first]);  // an unused lane copies a valid one
      for (int a = 0; a < 3; ++a) {
        origin[a][k] = f.origin[a];
        inverse[a][k] = f.inverse[a];
        if (k == 0) negative[a] = f.negative[a];
        coherent = coherent && f.negative[a] == negative[a];
      }
    }
    bound(lanes);
  }

  // The interval bounds over the rays `lanes` alone (valid ones), forwards or, once reverse() has succeeded,
  // backwards: an any-hit packet narrows them as its rays are answered.
  void bound(unsigned lanes) {
    const float(&o)[3][kPacketRays] = backwards_ ? back_origin_ : origin;
    const float(&inv)[3][kPacketRays] = backwards_ ? back_inverse_ : inverse;
    for (int a = 0; a < 3; ++a) {
      const int first = __builtin_ctz(lanes);
      float o_lo = o[a][first], o_hi = o_lo, i_lo = inv[a][first], i_hi = i_lo;
      for (unsigned m = lanes & (lanes - 1); m; m &= m - 1) {
        const int k = __builtin_ctz(m);
        o_lo = std::min(o_lo, o[a][k]), o_hi = std::max(o_hi, o[a][k]);
        i_lo = std::min(i_lo, inv[a][k]), i_hi = std::max(i_hi, inv[a][k]);
      }
      const bool sign = backwards_ ? !negative[a] : negative[a];
      interval_negative[a] = sign;
      entry_origin[a] = sign ? o_lo : o_hi;
      exit_origin[a] = sign ? o_hi : o_lo;
      inverse_lo[a] = i_lo;
      inverse_hi[a] = i_hi;
    }
  }

  // Bounds the segments o + t·d, t in [0, t_end], of the valid rays backwards from now on: from
  // their ends e = o + t_end·d toward their origins, e + s·(o − e) for s in [0, 1] (the interval
  // test then takes distances s, bounded by 1). Rays that end at one point — shadow rays to a
  // point light — have one origin backwards, and the intervals are as tight as an eye packet's,
  // where forwards their spread origins and converging directions make them loose. Returns false
  // (nothing changed) where a reversed direction's sign is not the opposite of the ray's (a
  // component too small to invert), or the ends spread as far as the origins.
  bool reverse(const Ray* rays, double t_end) {
    for (unsigned m = valid; m; m &= m - 1) {
      const int k = __builtin_ctz(m);
      const Vec3d end = rays[k].at(t_end);
      const FloatRay back(Ray{end, rays[k].origin - end});
      for (int a = 0; a < 3; ++a) {
        if (back.negative[a] == negative[a]) return false;
        back_origin_[a][k] = back.origin[a];
        back_inverse_[a][k] = back.inverse[a];
      }
    }
    float forward_spread = 0;
    for (int a = 0; a < 3; ++a) forward_spread += std::abs(entry_origin[a] - exit_origin[a]);
    backwards_ = true;
    bound(valid);
    float backward_spread = 0;
    for (int a = 0; a < 3; ++a) backward_spread += std::abs(entry_origin[a] - exit_origin[a]);
    if (backward_spread < forward_spread) return true;
    backwards_ = false;  // forwards is as tight
    bound(valid);
    return false;
  }

  // The node's lanes that some ray of the packet may enter before `bound`, and a lower bound of
  // each one's entry distance over the rays. planes(a, near) gives the lanes' near (or far) plane
  // coordinates on axis a, as the rays' signs pick them. With the same signs on an axis, a ray's
  // distance (p − o)·inv to a plane is monotone in o and in inv, so the extremes over the packet
  // lie at the corners of the intervals.
  template <typename Planes>
  unsigned enter_lanes(const Planes& planes, float bound, unsigned lanes, Floats8& t_near) const {
    Floats8 t0 = Floats8::all(0), t1 = Floats8::all(bound);
    for (int a = 0; a < 3; ++a) {
      const Floats8 lo = Floats8::all(inverse_lo[a]), hi = Floats8::all(inverse_hi[a]);
      const Floats8 to_entry = planes(a, true) - Floats8::all(entry_origin[a]);
      const Floats8 to_exit = planes(a, false) - Floats8::all(exit_origin[a]);
      t0 = max(t0, min(to_entry * lo, to_entry * hi));
      t1 = min(t1, max(to_exit * lo, to_exit * hi));
    }
    t_near = t0;
    return less_equal(t0, t1 * Floats8::all(kIntervalSlack)) & lanes;
  }

  // The node's lane boxes in world coordinates on the float boxes.
  unsigned enter_lanes(const WideBoxes& boxes, const WideNode& node, float bound, Floats8& t_near) const {
    return enter_lanes(
        [&](int a, bool near) { return Floats8::load(interval_negative[a] == near ? boxes.hi[a] : boxes.lo[a]); },
        bound, node.valid, t_near);
  }
  // The same on the quantised boxes, decoded to world coordinates (origin + q·scale).
  unsigned enter_lanes(const WideNode& node, float bound, Floats8& t_near) const {
    return enter_lanes(
        [&](int a, bool near) {
          return multiply_add(quantised(interval_negative[a] == near ? node.hi[a] : node.lo[a]),
                              Floats8::all(node.scale[a]), Floats8::all(node.origin[a]));
        },
        bound, node.valid, t_near);
  }

  // The rays (bit k: lane k) that enter lane `lane`'s box before their own bounds (bounds[k]),
  // each tested as the single-ray test tests it (wide_box_test.h, the same arithmetic): distance
  // planes(a, near) to axis a's near (or far) plane in every ray's lane.
  template <typename Planes> unsigned rays_entering(const Planes& planes, const Floats8& bounds) const {
    Floats8 t0 = Floats8::all(0), t1 = bounds;
    for (int a = 0; a < 3; ++a) {
      t0 = max(t0, planes(a, true));
      t1 = min(t1, planes(a, false));
    }
    return less_equal(t0, t1 * Floats8::all(kSlabSlack)) & valid;
  }
  unsigned rays_entering(const WideBoxes& boxes, int lane, const Floats8& bounds) const {
    return rays_entering(
        [&](int a, bool near) {
          const float side = negative[a] == near ? boxes.hi[a][lane] : boxes.lo[a][lane];
          return (Floats8::all(side) - Floats8::load(origin[a])) * Floats8::load(inverse[a]);
        },
        bounds);
  }
  unsigned rays_entering(const WideNode& node, int lane, const Floats8& bounds) const {
    return rays_entering(
        [&](int a, bool near) {
          const Floats8 inv = Floats8::load(inverse[a]);
          const Floats8 scale = Floats8::all(node.scale[a]) * inv;
          const Floats8 offset = (Floats8::all(node.origin[a]) - Floats8::load(origin[a])) * inv;
          const float q = negative[a] == near ? node.hi[a][lane] : node.lo[a][lane];
          return multiply_add(Floats8::all(q), scale, offset);
        },
        bounds);
  }

 private:
  bool backwards_ = false;
  alignas(32) float back_origin_[3][kPacketRays];  // reverse(): each ray's end, and its reversed inverse direction
  alignas(32) float back_inverse_[3][kPacketRays];

  static Floats8 quantised(const std::uint8_t* q) {
#if defined(__AVX2__) && defined(__FMA__)
    return {_mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(q))))};
#else
    return Floats8::each([q](int k) { return static_cast<float>(q[k]); });
#endif
  }
};

}  // namespace cglab::raytrace
