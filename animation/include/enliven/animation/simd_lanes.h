// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Float lanes across characters for the per-frame passes: a pass written once over a lane
// type L runs 4 characters at a time with SSE2 (the default x86-64 target), 8 with AVX
// (a translation unit built with -mavx2, chosen at run time), or 1 with plain floats
// elsewhere. Every operation is the IEEE operation the scalar code does, in the same
// order, so a pass gives the scalar code's bits on any width (no FMA: the AVX2 unit is
// built with -ffp-contract=off).
//
// Clamp follows std::clamp exactly, including which operand it returns for equal values
// (+0 and -0), which the SSE instructions do only with their operands in the order used
// here. (In the animation library, the lowest layer, so that fast_trig.h's polynomials and
// the runtime's passes share these types.)

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace enliven::simd {

/// 32-bit integer lanes beside the float ones (the noise's hash bits): load, and, xor,
/// negate, and the conversions to and from float that static_cast does on int32_t.
struct U1 {
  uint32_t v;
  static U1 Load(const uint32_t* p) { return {*p}; }
  static U1 Set(uint32_t x) { return {x}; }
  friend U1 operator&(U1 a, U1 b) { return {a.v & b.v}; }
  friend U1 operator^(U1 a, U1 b) { return {a.v ^ b.v}; }
  friend U1 Negate(U1 a) { return {0u - a.v}; }
};

/// One lane: plain floats (the fallback, and the reference the wide types must equal).
struct F1 {
  static constexpr int kWidth = 1;
  using Mask = bool;
  using U = U1;
  float v;
  static F1 Load(const float* p) { return {*p}; }
  static F1 Set(float x) { return {x}; }
  void Store(float* p) const { *p = v; }
  friend F1 operator+(F1 a, F1 b) { return {a.v + b.v}; }
  friend F1 operator-(F1 a, F1 b) { return {a.v - b.v}; }
  friend F1 operator*(F1 a, F1 b) { return {a.v * b.v}; }
  friend F1 operator/(F1 a, F1 b) { return {a.v / b.v}; }
  friend F1 operator-(F1 a) { return {-a.v}; }
  friend bool operator<(F1 a, F1 b) { return a.v < b.v; }
  friend bool operator>(F1 a, F1 b) { return a.v > b.v; }
  friend bool operator>=(F1 a, F1 b) { return a.v >= b.v; }
  friend F1 Select(bool m, F1 a, F1 b) { return m ? a : b; }
  friend F1 Abs(F1 a) { return {std::fabs(a.v)}; }
  friend F1 Sqrt(F1 a) { return {std::sqrt(a.v)}; }
  static bool MaskFrom(const uint8_t* p) { return *p != 0; }
  /// static_cast<float>(static_cast<int32_t>(u)).
  static F1 FromInt(U1 u) { return {static_cast<float>(static_cast<int32_t>(u.v))}; }
  /// static_cast<int32_t>(a) (truncation), as bits.
  friend U1 Truncate(F1 a) { return {static_cast<uint32_t>(static_cast<int32_t>(a.v))}; }
};
inline bool And(bool a, bool b) { return a && b; }
inline bool Not(bool a) { return !a; }

#if defined(__SSE2__)
struct U4 {
  __m128i v;
  static U4 Load(const uint32_t* p) {
    return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))};
  }
  static U4 Set(uint32_t x) { return {_mm_set1_epi32(static_cast<int>(x))}; }
  friend U4 operator&(U4 a, U4 b) { return {_mm_and_si128(a.v, b.v)}; }
  friend U4 operator^(U4 a, U4 b) { return {_mm_xor_si128(a.v, b.v)}; }
  friend U4 Negate(U4 a) { return {_mm_sub_epi32(_mm_setzero_si128(), a.v)}; }
};

struct F4 {
  static constexpr int kWidth = 4;
  using U = U4;
  struct Mask {
    __m128 m;
  };
  __m128 v;
  static F4 Load(const float* p) { return {_mm_loadu_ps(p)}; }
  static F4 Set(float x) { return {_mm_set1_ps(x)}; }
  void Store(float* p) const { _mm_storeu_ps(p, v); }
  friend F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
  friend F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
  friend F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
  friend F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
  friend F4 operator-(F4 a) { return {_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))}; }
  friend Mask operator<(F4 a, F4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
  friend Mask operator>(F4 a, F4 b) { return {_mm_cmpgt_ps(a.v, b.v)}; }
  friend Mask operator>=(F4 a, F4 b) { return {_mm_cmpge_ps(a.v, b.v)}; }
  friend F4 Select(Mask m, F4 a, F4 b) {
    return {_mm_or_ps(_mm_and_ps(m.m, a.v), _mm_andnot_ps(m.m, b.v))};
  }
  friend F4 Abs(F4 a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)}; }
  friend F4 Sqrt(F4 a) { return {_mm_sqrt_ps(a.v)}; }
  // minps(x, y) is x < y ? x : y, maxps(x, y) is x > y ? x : y.
  friend F4 Clamp(F4 x, F4 lo, F4 hi) { return {_mm_max_ps(lo.v, _mm_min_ps(hi.v, x.v))}; }
  /// Lanes whose byte is not zero.
  static Mask MaskFrom(const uint8_t* p) {
    const __m128i b = _mm_setr_epi32(p[0], p[1], p[2], p[3]);
    return {_mm_castsi128_ps(_mm_cmpgt_epi32(b, _mm_setzero_si128()))};
  }
  static F4 FromInt(U4 u) { return {_mm_cvtepi32_ps(u.v)}; }
  friend U4 Truncate(F4 a) { return {_mm_cvttps_epi32(a.v)}; }
};
inline F4::Mask And(F4::Mask a, F4::Mask b) { return {_mm_and_ps(a.m, b.m)}; }
inline F4::Mask Not(F4::Mask a) {
  return {_mm_xor_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(-1)))};
}
#endif

#if defined(__AVX__)
#if defined(__AVX2__)
struct U8 {
  __m256i v;
  static U8 Load(const uint32_t* p) {
    return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))};
  }
  static U8 Set(uint32_t x) { return {_mm256_set1_epi32(static_cast<int>(x))}; }
  friend U8 operator&(U8 a, U8 b) { return {_mm256_and_si256(a.v, b.v)}; }
  friend U8 operator^(U8 a, U8 b) { return {_mm256_xor_si256(a.v, b.v)}; }
  friend U8 Negate(U8 a) { return {_mm256_sub_epi32(_mm256_setzero_si256(), a.v)}; }
};
#endif

struct F8 {
  static constexpr int kWidth = 8;
  struct Mask {
    __m256 m;
  };
  __m256 v;
  static F8 Load(const float* p) { return {_mm256_loadu_ps(p)}; }
  static F8 Set(float x) { return {_mm256_set1_ps(x)}; }
  void Store(float* p) const { _mm256_storeu_ps(p, v); }
  friend F8 operator+(F8 a, F8 b) { return {_mm256_add_ps(a.v, b.v)}; }
  friend F8 operator-(F8 a, F8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
  friend F8 operator*(F8 a, F8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
  friend F8 operator/(F8 a, F8 b) { return {_mm256_div_ps(a.v, b.v)}; }
  friend F8 operator-(F8 a) { return {_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))}; }
  friend Mask operator<(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
  friend Mask operator>(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
  friend Mask operator>=(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)}; }
  friend F8 Select(Mask m, F8 a, F8 b) { return {_mm256_blendv_ps(b.v, a.v, m.m)}; }
  friend F8 Abs(F8 a) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)}; }
  friend F8 Sqrt(F8 a) { return {_mm256_sqrt_ps(a.v)}; }
  friend F8 Clamp(F8 x, F8 lo, F8 hi) {
    return {_mm256_max_ps(lo.v, _mm256_min_ps(hi.v, x.v))};
  }
  static Mask MaskFrom(const uint8_t* p) {
    const __m256i b = _mm256_setr_epi32(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    return {_mm256_castsi256_ps(_mm256_cmpgt_epi32(b, _mm256_setzero_si256()))};
  }
#if defined(__AVX2__)
  using U = U8;
  static F8 FromInt(U8 u) { return {_mm256_cvtepi32_ps(u.v)}; }
  friend U8 Truncate(F8 a) { return {_mm256_cvttps_epi32(a.v)}; }
#endif
};
inline F8::Mask And(F8::Mask a, F8::Mask b) { return {_mm256_and_ps(a.m, b.m)}; }
inline F8::Mask Not(F8::Mask a) {
  return {_mm256_xor_ps(a.m, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))};
}
#endif

/// std::clamp of one lane (the wide types have their own, the same lane by lane: lo when
/// x < lo, else hi when hi < x, else x).
inline F1 Clamp(F1 x, F1 lo, F1 hi) { return {x.v < lo.v ? lo.v : (hi.v < x.v ? hi.v : x.v)}; }

}  // namespace enliven::simd
