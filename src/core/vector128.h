// 128-bit lanes for the hot loops of builds without AVX2 — above all the browser build, where
// these GCC/Clang vector types become WebAssembly SIMD128 instructions (docs/reference.md,
// "Browser build"). The types are plain vector extensions, so the same code compiles to SSE2 on
// x86-64, where the native tests compare it with the scalar loops bit for bit. The helpers keep the
// scalar code's exact semantics: max_of/min_of are std::max/std::min lane by lane (a NaN second
// operand gives the first back: WebAssembly's pmax/pmin), select is `mask ? a : b`.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

namespace cglab::vector128 {

using Float4 = float __attribute__((vector_size(16)));
using Int4 = std::int32_t __attribute__((vector_size(16)));
using Double2 = double __attribute__((vector_size(16)));
using Long2 = std::int64_t __attribute__((vector_size(16)));

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline Double2 load2(const double* p) {
  Double2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, Float4 v) { std::memcpy(p, &v, sizeof v); }
inline void store2(double* p, Double2 v) { std::memcpy(p, &v, sizeof v); }

// std::max(a, b) and std::min(a, b) in each lane: (a < b) ? b : a and (b < a) ? b : a. In the
// page named as WebAssembly's pmax/pmin, which are exactly these: left to itself, clang may match
// the select to f32x4.max/min instead (equal but for the sign of zero), which propagate NaN and
// cost browsers on x86 about eight instructions each where pmax/pmin cost one.
#if defined(__wasm_simd128__)
inline Float4 max_of(Float4 a, Float4 b) {
  return reinterpret_cast<Float4>(wasm_f32x4_pmax(reinterpret_cast<v128_t>(a), reinterpret_cast<v128_t>(b)));
}
inline Float4 min_of(Float4 a, Float4 b) {
  return reinterpret_cast<Float4>(wasm_f32x4_pmin(reinterpret_cast<v128_t>(a), reinterpret_cast<v128_t>(b)));
}
#else
inline Float4 max_of(Float4 a, Float4 b) { return a < b ? b : a; }
inline Float4 min_of(Float4 a, Float4 b) { return b < a ? b : a; }
#endif

// Bit k set where lane k of a comparison's mask is true (all ones).
inline unsigned lane_bits4(Int4 mask) {
#if defined(__wasm_simd128__)
  return wasm_i32x4_bitmask(reinterpret_cast<v128_t>(mask));
#else
  unsigned bits = 0;
  for (int k = 0; k < 4; ++k) bits |= static_cast<unsigned>(mask[k] & 1) << k;
  return bits;
#endif
}
inline unsigned lane_bits2(Long2 mask) {
#if defined(__wasm_simd128__)
  return wasm_i64x2_bitmask(reinterpret_cast<v128_t>(mask));
#else
  return static_cast<unsigned>(mask[0] & 1) | static_cast<unsigned>(mask[1] & 1) << 1;
#endif
}

// Four bytes, each converted to float (exactly: 0..255). Converted as signed integers, which they
// equal: browsers on x86 have no unsigned conversion instruction and emulate f32x4.convert_u32x4.
inline Float4 bytes_to_float4(const std::uint8_t* p) {
#if defined(__wasm_simd128__)
  const v128_t bytes = wasm_v128_load32_zero(p);
  return reinterpret_cast<Float4>(
      wasm_f32x4_convert_i32x4(wasm_u32x4_extend_low_u16x8(wasm_u16x8_extend_low_u8x16(bytes))));
#else
  return Float4{static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), static_cast<float>(p[3])};
#endif
}

// IEEE square root in each lane (std::sqrt's result).
inline Double2 sqrt2(Double2 v) {
#if defined(__wasm_simd128__)
  return reinterpret_cast<Double2>(wasm_f64x2_sqrt(reinterpret_cast<v128_t>(v)));
#else
  return Double2{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}

}  // namespace cglab::vector128
