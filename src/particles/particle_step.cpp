// See particle_step.h.
#include "particles/particle_step.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "core/vector128.h"
#include "particles/wind_field.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(CGLAB_PARTICLE_STEP_BY_TWO)
#define CGLAB_PARTICLES_NATIVE 1
#include <immintrin.h>
#endif

namespace cglab::particles {

namespace {

constexpr std::size_t kBlock = 256;

// The passes are inlined into step_range_passes, which is compiled twice (target_clones): for AVX2, with
// 4-lane vectors, and for the baseline x86-64 (SSE2), chosen at load time by the CPU. Both run the
// same IEEE operations in the same order (no FMA contraction), so they give the same bits.
#define CGLAB_KERNEL [[gnu::always_inline]] inline

struct Arrays {
  double* __restrict px;
  double* __restrict py;
  double* __restrict pz;
  double* __restrict vx;
  double* __restrict vy;
  double* __restrict vz;
  const double* __restrict mass;
  std::int32_t* __restrict life;
};

// The arrays from particle `first` on.
Arrays arrays_from(ParticleState& s, std::size_t first) {
  return {s.px.data() + first, s.py.data() + first, s.pz.data() + first,   s.vx.data() + first,
          s.vy.data() + first, s.vz.data() + first, s.mass.data() + first, s.life.data() + first};
}

// Steps 1 and 2: forces from the old state, then explicit Euler. kTurbulent adds the graduate
// feature's wind field (wind_field.h) to v_wind; without it the loop is exactly the contract's.
template <bool kTurbulent> CGLAB_KERNEL void integrate(const ParticleParameters& q, Arrays a, std::size_t n) {
  const double ax = q.attractor.x, ay = q.attractor.y, az = q.attractor.z;
  const double wind_x = q.wind.x, wind_y = q.wind.y, wind_z = q.wind.z;
  const double k1 = q.k1, k2 = q.k2, dt = q.dt;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = ax - a.px[i], dy = ay - a.py[i], dz = az - a.pz[i];
    const double r2 = dx * dx + dy * dy + dz * dz;
    // k1·d/r² with d = (dx,dy,dz)/r is k1·(dx,dy,dz)/r³.
    // Computed unconditionally and then selected, so the loop has no branch to vectorise around.
    const double unguarded = k1 / (r2 * std::sqrt(r2));
    const double s = r2 > 0 ? unguarded : 0.0;
    const double drag = k2 / a.mass[i];
    const double old_vx = a.vx[i], old_vy = a.vy[i], old_vz = a.vz[i];
    double wx = wind_x, wy = wind_y, wz = wind_z;
    if constexpr (kTurbulent) {
      const Vec3d w = wind_at({wind_x, wind_y, wind_z}, q.turbulence, q.turbulence_scale, {a.px[i], a.py[i], a.pz[i]});
      wx = w.x, wy = w.y, wz = w.z;
    }
    const double accx = s * dx - drag * (old_vx - wx);
    const double accy = s * dy - drag * (old_vy - wy);
    const double accz = s * dz - drag * (old_vz - wz);
    a.px[i] += dt * old_vx;
    a.py[i] += dt * old_vy;
    a.pz[i] += dt * old_vz;
    a.vx[i] = old_vx + dt * accx;
    a.vy[i] = old_vy + dt * accy;
    a.vz[i] = old_vz + dt * accz;
  }
}

// Calls visit(i) for each i < n with flags[i] set, skipping eight clear flags at a time (flags are
// rare: a particle inside a sphere, or one to re-emit).
template <typename Visit> CGLAB_KERNEL void for_each_set(const std::uint8_t* flags, std::size_t n, const Visit& visit) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, flags + i, 8);
    if (word == 0) continue;
    for (std::size_t k = i; k < i + 8; ++k)
      if (flags[k]) visit(k);
  }
  for (; i < n; ++i)
    if (flags[i]) visit(i);
}

// Step 3 for one sphere. With e = p − c, n = e/|e|: v·n < 0 ⇔ v·e < 0, and
// v_t − c·v_n = v − (1 + c)(v·e)e/|e|², which needs no square root. Few particles are inside a
// sphere in any step, so the vectorised pass only finds them, without the division (which would
// otherwise bound the whole step: four per particle), and the response is computed for those
// alone — the same operations in the same order, so the same bits.
template <bool kPushOut> CGLAB_KERNEL void collide(const Obstacle& o, double restitution, Arrays a, std::size_t n,
                                                   std::uint8_t* __restrict hits) {
  const double cx = o.center.x, cy = o.center.y, cz = o.center.z;
  const double r2 = o.radius * o.radius, bounce = 1.0 + restitution;
  std::uint8_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ex = a.px[i] - cx, ey = a.py[i] - cy, ez = a.pz[i] - cz;
    const double e2 = ex * ex + ey * ey + ez * ez;
    const double ve = a.vx[i] * ex + a.vy[i] * ey + a.vz[i] * ez;
    const std::uint8_t hit = (e2 < r2) & (ve < 0);
    hits[i] = hit;
    any |= hit;
  }
  if (!any) return;
  for_each_set(hits, n, [&](std::size_t i) {
    const double ex = a.px[i] - cx, ey = a.py[i] - cy, ez = a.pz[i] - cz;
    const double e2 = ex * ex + ey * ey + ez * ez;
    const double ve = a.vx[i] * ex + a.vy[i] * ey + a.vz[i] * ez;
    const double k = bounce * ve / e2;
    a.vx[i] -= k * ex;
    a.vy[i] -= k * ey;
    a.vz[i] -= k * ez;
    if constexpr (kPushOut) {
      const double out = o.radius / std::sqrt(e2) - 1.0;
      a.px[i] += out * ex;
      a.py[i] += out * ey;
      a.pz[i] += out * ez;
    }
  });
}

// Step 4: lifetimes and the re-emission test, as one flag per particle.
CGLAB_KERNEL void age(const ParticleParameters& q, Arrays a, std::size_t n, std::uint8_t* __restrict flags) {
  const double ax = q.attractor.x, ay = q.attractor.y, az = q.attractor.z;
  const double far2 = q.far * q.far, near2 = q.near * q.near;
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t life = a.life[i] - 1;
    a.life[i] = life;
    const double p2 = a.px[i] * a.px[i] + a.py[i] * a.py[i] + a.pz[i] * a.pz[i];
    const double dx = a.px[i] - ax, dy = a.py[i] - ay, dz = a.pz[i] - az;
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double v2 = a.vx[i] * a.vx[i] + a.vy[i] * a.vy[i] + a.vz[i] * a.vz[i];
    // Written so that NaN compares false and so flags the particle: !(p2 <= far2), !(v2 <= max).
    // |p|² <= DBL_MAX too, so that a `far` beyond 1e154 (far² = inf) cannot let a position run to
    // infinity and be written into a state CSV.
    const bool gone = (life <= 0) | !(p2 <= far2) | !(p2 <= DBL_MAX) | (d2 < near2) | !(v2 <= DBL_MAX);
    flags[i] = gone ? 1 : 0;
  }
}

#if defined(__wasm_simd128__) || defined(CGLAB_PARTICLE_STEP_BY_TWO)
// ---- The page's fused step: two particles per WebAssembly SIMD128 instruction. ----
// The passes' collision and lifetime loops stay scalar under clang (it ignores __restrict on
// struct members, so it cannot prove the arrays apart), and the page paid for each pass over a
// block. As natively with AVX-512 (below), the whole step runs in one pass instead, a pair of
// particles in registers, the rare bounce a branch per obstacle taken when either lane is inside
// and moving inward. Every lane runs the passes' IEEE operations in their order, so the same bits.
// (CGLAB_PARTICLE_STEP_BY_TWO compiles it natively too, for the test that holds it equal to the
// passes: tests/particles/particle_step_by_two_test.cpp.)
void step_fused_by_two(const ParticleParameters& q, ParticleState& state, std::size_t begin, std::size_t pairs,
                       std::vector<std::uint32_t>& to_emit) {
  using vector128::Double2;
  using vector128::lane_bits2;
  using vector128::load2;
  using vector128::store2;
  const Double2 zero{}, one = zero + 1.0;
  const Double2 ax = zero + q.attractor.x, ay = zero + q.attractor.y, az = zero + q.attractor.z;
  const Double2 wind_x = zero + q.wind.x, wind_y = zero + q.wind.y, wind_z = zero + q.wind.z;
  const Double2 k1 = zero + q.k1, k2 = zero + q.k2, dt = zero + q.dt, bounce = zero + (1.0 + q.restitution);
  const Double2 far2 = zero + q.far * q.far, near2 = zero + q.near * q.near, largest = zero + DBL_MAX;
  const auto norm2 = [](Double2 x, Double2 y, Double2 z) { return x * x + y * y + z * z; };
  const auto [px, py, pz, vx, vy, vz, mass, life] = arrays_from(state, 0);
  for (std::size_t i = begin, end = begin + 2 * pairs; i < end; i += 2) {
    // Steps 1 and 2 (integrate): forces from the old state, explicit Euler.
    const Double2 old_px = load2(px + i), old_py = load2(py + i), old_pz = load2(pz + i);
    const Double2 old_vx = load2(vx + i), old_vy = load2(vy + i), old_vz = load2(vz + i);
    const Double2 dx = ax - old_px, dy = ay - old_py, dz = az - old_pz;
    const Double2 r2 = norm2(dx, dy, dz);
    const Double2 unguarded = k1 / (r2 * vector128::sqrt2(r2));
    const Double2 s = r2 > zero ? unguarded : zero;
    const Double2 drag = k2 / load2(mass + i);
    Double2 x = old_px + dt * old_vx, y = old_py + dt * old_vy, z = old_pz + dt * old_vz;
    Double2 u = old_vx + dt * (s * dx - drag * (old_vx - wind_x));
    Double2 v = old_vy + dt * (s * dy - drag * (old_vy - wind_y));
    Double2 w = old_vz + dt * (s * dz - drag * (old_vz - wind_z));
    // Step 3 (collide), each sphere on the result of the previous one.
    // The inward test waits until a lane is inside: most pairs are in no sphere, and the page is
    // bound by the instructions it runs.
    for (const Obstacle& o : q.obstacles) {
      const Double2 ex = x - o.center.x, ey = y - o.center.y, ez = z - o.center.z;
      const Double2 e2 = norm2(ex, ey, ez);
      const auto inside = e2 < o.radius * o.radius;
      if (lane_bits2(inside) == 0) [[likely]]
        continue;
      const Double2 ve = u * ex + v * ey + w * ez;
      const auto hit = inside & (ve < zero);
      if (lane_bits2(hit) == 0) continue;
      const Double2 k = bounce * ve / e2;
      u = hit ? u - k * ex : u;
      v = hit ? v - k * ey : v;
      w = hit ? w - k * ez : w;
      if (q.push_out) {
        const Double2 out = o.radius / vector128::sqrt2(e2) - one;
        x = hit ? x + out * ex : x;
        y = hit ? y + out * ey : y;
        z = hit ? z + out * ez : z;
      }
    }
    store2(px + i, x), store2(py + i, y), store2(pz + i, z);
    store2(vx + i, u), store2(vy + i, v), store2(vz + i, w);
    // Step 4 (age): life − 1 and the re-emission test, NaN flagging as in the passes.
    const Double2 p2 = norm2(x, y, z), d2 = norm2(x - ax, y - ay, z - az), v2 = norm2(u, v, w);
    const auto kept = (p2 <= far2) & (p2 <= largest) & ~(d2 < near2) & (v2 <= largest);
    vector128::Int4 lives{};  // the pair's lives in lanes 0 and 1
    std::memcpy(&lives, life + i, 2 * sizeof(std::int32_t));
    lives -= 1;
    std::memcpy(life + i, &lives, 2 * sizeof(std::int32_t));
    unsigned gone = (vector128::lane_bits4(lives <= 0) | ~lane_bits2(kept)) & 3u;
    for (; gone != 0; gone &= gone - 1)
      to_emit.push_back(static_cast<std::uint32_t>(i + unsigned(__builtin_ctz(gone))));
  }
}
#endif

// ---- Native x86-64 section: the fused AVX-512 step. ----
// The passes above are each bound by the arithmetic in L1 or by memory, never both at once: while
// a block's obstacles and lifetimes are computed from L1, no load misses, and the hardware
// prefetchers (which follow the misses) leave the memory idle. On 1,000,000 particles the time is
// about their sum. One pass that loads a particle's state once, runs the whole step in registers
// and stores it back keeps the loads streaming while it computes: measured on AMD Zen 5, 1.9×
// the passes' particle-steps/s on one thread, at the memory bandwidth (docs/particles.md,
// "Performance"). Eight particles per iteration; the rare bounce is a branch per obstacle taken
// when any of the eight lanes is inside and moving inward, computed for those lanes alone under a
// mask. Every lane runs the same IEEE operations in the same order as the passes (no FMA), so the
// results are the same bits (tests/particles/particle_step_test.cpp compares the two).
#if CGLAB_PARTICLES_NATIVE
#define CGLAB_AVX512 __attribute__((target("avx512f,avx512vl")))

bool cpu_has_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return has;
}

// √x in every lane (GCC 12 warns of _mm512_sqrt_pd's undefined pass-through operand).
CGLAB_AVX512 inline __m512d sqrt8(__m512d x) { return _mm512_maskz_sqrt_pd(__mmask8(0xff), x); }
// |(x, y, z)|² as the passes compute it: (x·x + y·y) + z·z.
CGLAB_AVX512 inline __m512d norm2(__m512d x, __m512d y, __m512d z) {
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(x, x), _mm512_mul_pd(y, y)), _mm512_mul_pd(z, z));
}
CGLAB_AVX512 inline __m512d dot(__m512d ax, __m512d ay, __m512d az, __m512d bx, __m512d by, __m512d bz) {
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ax, bx), _mm512_mul_pd(ay, by)), _mm512_mul_pd(az, bz));
}

// Steps particles [begin, begin + 8·groups) (turbulence off) and appends the re-emitted ones.
CGLAB_AVX512 void step_fused_avx512(const ParticleParameters& q, ParticleState& state, std::size_t begin,
                                    std::size_t groups, std::vector<std::uint32_t>& to_emit) {
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d ax = _mm512_set1_pd(q.attractor.x), ay = _mm512_set1_pd(q.attractor.y),
                az = _mm512_set1_pd(q.attractor.z);
  const __m512d wind_x = _mm512_set1_pd(q.wind.x), wind_y = _mm512_set1_pd(q.wind.y), wind_z = _mm512_set1_pd(q.wind.z);
  const __m512d k1 = _mm512_set1_pd(q.k1), k2 = _mm512_set1_pd(q.k2), dt = _mm512_set1_pd(q.dt);
  const __m512d bounce = _mm512_set1_pd(1.0 + q.restitution);
  const __m512d far2 = _mm512_set1_pd(q.far * q.far), near2 = _mm512_set1_pd(q.near * q.near),
                largest = _mm512_set1_pd(DBL_MAX);
  const Obstacle* const obstacles = q.obstacles.data();
  const std::size_t obstacle_count = q.obstacles.size();
  const bool push_out = q.push_out;
  const auto [px, py, pz, vx, vy, vz, mass, life] = arrays_from(state, 0);
  for (std::size_t i = begin, end = begin + 8 * groups; i < end; i += 8) {
    // Steps 1 and 2 (integrate): forces from the old state, explicit Euler.
    const __m512d old_px = _mm512_loadu_pd(px + i), old_py = _mm512_loadu_pd(py + i), old_pz = _mm512_loadu_pd(pz + i);
    const __m512d old_vx = _mm512_loadu_pd(vx + i), old_vy = _mm512_loadu_pd(vy + i), old_vz = _mm512_loadu_pd(vz + i);
    const __m512d dx = _mm512_sub_pd(ax, old_px), dy = _mm512_sub_pd(ay, old_py), dz = _mm512_sub_pd(az, old_pz);
    const __m512d r2 = norm2(dx, dy, dz);
    const __m512d s = _mm512_maskz_div_pd(_mm512_cmp_pd_mask(r2, zero, _CMP_GT_OQ), k1, _mm512_mul_pd(r2, sqrt8(r2)));
    const __m512d drag = _mm512_div_pd(k2, _mm512_loadu_pd(mass + i));
    const __m512d acc_x = _mm512_sub_pd(_mm512_mul_pd(s, dx), _mm512_mul_pd(drag, _mm512_sub_pd(old_vx, wind_x)));
    const __m512d acc_y = _mm512_sub_pd(_mm512_mul_pd(s, dy), _mm512_mul_pd(drag, _mm512_sub_pd(old_vy, wind_y)));
    const __m512d acc_z = _mm512_sub_pd(_mm512_mul_pd(s, dz), _mm512_mul_pd(drag, _mm512_sub_pd(old_vz, wind_z)));
    __m512d x = _mm512_add_pd(old_px, _mm512_mul_pd(dt, old_vx)), y = _mm512_add_pd(old_py, _mm512_mul_pd(dt, old_vy)),
            z = _mm512_add_pd(old_pz, _mm512_mul_pd(dt, old_vz));
    __m512d u = _mm512_add_pd(old_vx, _mm512_mul_pd(dt, acc_x)), v = _mm512_add_pd(old_vy, _mm512_mul_pd(dt, acc_y)),
            w = _mm512_add_pd(old_vz, _mm512_mul_pd(dt, acc_z));
    // Step 3 (collide), each sphere on the result of the previous one.
    for (std::size_t k = 0; k < obstacle_count; ++k) {
      const Obstacle& o = obstacles[k];
      const __m512d ex = _mm512_sub_pd(x, _mm512_set1_pd(o.center.x)),
                    ey = _mm512_sub_pd(y, _mm512_set1_pd(o.center.y)),
                    ez = _mm512_sub_pd(z, _mm512_set1_pd(o.center.z));
      const __m512d e2 = norm2(ex, ey, ez), ve = dot(u, v, w, ex, ey, ez);
      const __mmask8 hit = _mm512_cmp_pd_mask(e2, _mm512_set1_pd(o.radius * o.radius), _CMP_LT_OQ) &
                           _mm512_cmp_pd_mask(ve, zero, _CMP_LT_OQ);
      if (hit == 0) [[likely]]
        continue;
      const __m512d kk = _mm512_maskz_div_pd(hit, _mm512_mul_pd(bounce, ve), e2);
      u = _mm512_mask_sub_pd(u, hit, u, _mm512_mul_pd(kk, ex));
      v = _mm512_mask_sub_pd(v, hit, v, _mm512_mul_pd(kk, ey));
      w = _mm512_mask_sub_pd(w, hit, w, _mm512_mul_pd(kk, ez));
      if (push_out) {
        const __m512d out = _mm512_sub_pd(_mm512_maskz_div_pd(hit, _mm512_set1_pd(o.radius), sqrt8(e2)), one);
        x = _mm512_mask_add_pd(x, hit, x, _mm512_mul_pd(out, ex));
        y = _mm512_mask_add_pd(y, hit, y, _mm512_mul_pd(out, ey));
        z = _mm512_mask_add_pd(z, hit, z, _mm512_mul_pd(out, ez));
      }
    }
    _mm512_storeu_pd(px + i, x), _mm512_storeu_pd(py + i, y), _mm512_storeu_pd(pz + i, z);
    _mm512_storeu_pd(vx + i, u), _mm512_storeu_pd(vy + i, v), _mm512_storeu_pd(vz + i, w);
    // Step 4 (age): life − 1 and the re-emission test, NaN flagging as in the passes.
    const __m256i lives =
        _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(life + i)), _mm256_set1_epi32(1));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(life + i), lives);
    const __m512d p2 = norm2(x, y, z);
    const __m512d d2 = norm2(_mm512_sub_pd(x, ax), _mm512_sub_pd(y, ay), _mm512_sub_pd(z, az));
    const __m512d v2 = norm2(u, v, w);
    const __mmask8 kept = _mm512_cmp_pd_mask(p2, far2, _CMP_LE_OQ) & _mm512_cmp_pd_mask(p2, largest, _CMP_LE_OQ) &
                          _mm512_cmp_pd_mask(d2, near2, _CMP_NLT_UQ) & _mm512_cmp_pd_mask(v2, largest, _CMP_LE_OQ);
    unsigned gone = (_mm256_cmple_epi32_mask(lives, _mm256_setzero_si256()) | unsigned(~kept)) & 0xffu;
    for (; gone != 0; gone &= gone - 1)
      to_emit.push_back(static_cast<std::uint32_t>(i + unsigned(__builtin_ctz(gone))));
  }
}
#endif

}  // namespace

// The blocked passes: the step of every CPU and of the browser, and of the native path's last
// few particles (fewer than eight) and its turbulent wind.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
void step_range_passes(const ParticleParameters& q, ParticleState& s, std::size_t begin, std::size_t end,
                       std::vector<std::uint32_t>& to_emit) {
  std::uint8_t flags[kBlock], hits[kBlock];
  for (std::size_t b = begin; b < end; b += kBlock) {
    const std::size_t n = std::min(kBlock, end - b);
    const Arrays a = arrays_from(s, b);
    if (q.turbulence != 0)
      integrate<true>(q, a, n);
    else
      integrate<false>(q, a, n);
    for (const Obstacle& o : q.obstacles) {
      if (q.push_out)
        collide<true>(o, q.restitution, a, n, hits);
      else
        collide<false>(o, q.restitution, a, n, hits);
    }
    age(q, a, n, flags);
    for_each_set(flags, n, [&](std::size_t i) { to_emit.push_back(static_cast<std::uint32_t>(b + i)); });
  }
}

void step_range(const ParticleParameters& q, ParticleState& s, std::size_t begin, std::size_t end,
                std::vector<std::uint32_t>& to_emit) {
#if CGLAB_PARTICLES_NATIVE
  if (q.turbulence == 0 && cpu_has_avx512()) {
    const std::size_t groups = (end - begin) / 8;
    step_fused_avx512(q, s, begin, groups, to_emit);
    begin += 8 * groups;
  }
#elif defined(__wasm_simd128__) || defined(CGLAB_PARTICLE_STEP_BY_TWO)
  if (q.turbulence == 0) {
    const std::size_t pairs = (end - begin) / 2;
    step_fused_by_two(q, s, begin, pairs, to_emit);
    begin += 2 * pairs;
  }
#endif
  step_range_passes(q, s, begin, end, to_emit);
}

}  // namespace cglab::particles
