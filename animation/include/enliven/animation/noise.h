// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Smooth 1D gradient noise for the procedural controllers (idle noise, grip): Perlin's
// lattice gradient noise (Perlin 1985, "An Image Synthesizer") along time, one curve per
// channel, with the quintic fade 6t^5 - 15t^4 + 10t^3 of Perlin 2002 ("Improving Noise",
// SIGGRAPH 2002), whose zero first and second derivatives at the lattice points make the
// curve C2: no velocity or acceleration pops where one cell hands over to the next.
//
// Hand-written rather than glm::perlin because these channels only ever read noise along
// time, for which a 1D lattice is all they need, and glm::perlin(vec2, rep) measured
// ~85 ns per call here (Release, GCC 12, x86-64): the idle noise made 42 such calls per
// character per frame (4.4 us) and grip 14 (1.5 us), against ~25 ns for the whole
// per-frame layer. Here one channel costs ~4 ns alone, and a group of up to 16 channels
// that move together shares three hashes and one vector loop (~1.5 ns a channel).
// The gradients come from a counter-based hash of the lattice cell instead of a
// permutation table: nothing to share between threads, nothing that wraps (the cell is a
// 64-bit integer taken from a double, exact after years of play), and every character
// and channel reads its own stream.
//
// Plain integer and float arithmetic with no table or state, so the same binary gives the
// same bits (docs/determinism.md).

#include <cstdint>

namespace enliven::animation {

// Marks a loop over channels to be vectorised as a loop. GCC otherwise unrolls these
// short loops first and then vectorises the straight-line code only in some contexts
// (the gradient conversions stayed scalar once the loop sat inside a loop over
// characters); kept rolled, the loop vectoriser handles them everywhere.
#if defined(__GNUC__) && !defined(__clang__)
#define ENLIVEN_NOISE_VECTOR_LOOP _Pragma("GCC unroll 1")
#else
#define ENLIVEN_NOISE_VECTOR_LOOP
#endif

/// Channels that one AddGradientNoise call (one hash per lattice point) can serve.
inline constexpr int kNoiseChannelsPerHash = 16;

/// Lattice cells below this never alias another stream (2^40 cells: decades of play at
/// the fastest rate any controller allows). Noise coordinates are clamped to [0, this].
inline constexpr double kNoiseMaxCell = 1099511627776.0;

/// A 64-bit bijective mixer (the splitmix64 finaliser, Steele, Lea & Flood 2014, with
/// Stafford's "Mix13" constants): consecutive inputs give unrelated outputs.
constexpr uint64_t NoiseMix64(uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The hash of lattice point `cell` of stream `stream` of a character's `key`: the
/// splitmix64 output sequence of that key, with each stream 2^40 cells further along.
constexpr uint64_t NoiseLatticeHash(uint64_t key, uint64_t stream, uint64_t cell) {
  return NoiseMix64(key + ((stream << 40) + cell) * 0x9E3779B97F4A7C15ULL);
}

/// A lattice hash holds the gradients of 16 channels as 4-bit fields, 8 to each 32-bit
/// half. Field k of a half is masked in place and scaled by 2^-4k (exact in float), which
/// lets the compiler convert 4 channels at once (SSE2 has no per-lane shift); the top
/// field holds the sign bit, so it reads as signed, and its own offset gives it the same
/// 16 slopes.
inline constexpr uint32_t kNoiseGradientMask[8] = {0xFu,     0xF0u,     0xF00u,     0xF000u,
                                                   0xF0000u, 0xF00000u, 0xF000000u, 0xF0000000u};
inline constexpr float kNoiseGradientScale[8] = {4.0f / 15.0f,
                                                 4.0f / (16.0f * 15.0f),
                                                 4.0f / (256.0f * 15.0f),
                                                 4.0f / (4096.0f * 15.0f),
                                                 4.0f / (65536.0f * 15.0f),
                                                 4.0f / (1048576.0f * 15.0f),
                                                 4.0f / (16777216.0f * 15.0f),
                                                 4.0f / (268435456.0f * 15.0f)};
inline constexpr float kNoiseGradientOffset[8] = {-2.0f, -2.0f, -2.0f, -2.0f,
                                                  -2.0f, -2.0f, -2.0f, 2.0f / 15.0f};

/// Gradient of channel k (0..7) of one 32-bit half of a lattice hash: one of 16 slopes
/// spread evenly over [-2, 2], never 0 (unsigned nibble n gives 4n / 15 - 2, signed
/// nibble s gives (4s + 2) / 15). Slopes up to 2 make the noise span [-1, 1]. A handful
/// of gradients is enough for smooth noise; Perlin 2002 uses 12 directions in 3D.
constexpr float NoiseGradient(uint32_t half, int k) {
  const auto field = static_cast<int32_t>(half & kNoiseGradientMask[k]);
  return static_cast<float>(field) * kNoiseGradientScale[k] + kNoiseGradientOffset[k];
}

/// Perlin 2002's fade 6t^5 - 15t^4 + 10t^3: 0 and 1 at the ends with zero first and
/// second derivatives there.
constexpr float NoiseFade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

/// Noise inside one lattice cell, at `t` in [0, 1] between the lattice points with
/// gradients `g0` and `g1` (each in [-2, 2]): 0 at both lattice points, within [-1, 1]
/// (the peak, 1, is mid-cell between opposite extreme gradients).
constexpr float NoiseInCell(float g0, float g1, float t) {
  const float from_0 = g0 * t;
  const float from_1 = g1 * (t - 1.0f);
  return from_0 + NoiseFade(t) * (from_1 - from_0);
}

/// A noise coordinate split into its lattice cell and the position inside it.
struct NoiseCell {
  uint64_t cell = 0;
  float t = 0.0f;  ///< [0, 1), below 1 even after rounding
};

/// The largest float below 1.
inline constexpr float kNoiseBelowOne = 1.0f - 1.0f / 16777216.0f;

/// Splits `x` (cells, clamped to [0, kNoiseMaxCell]) exactly: the fraction is taken in
/// double before it is rounded to float, so it is as precise after a day as at start.
inline NoiseCell SplitNoiseCell(double x) {
  // Written so that NaN lands on 0 too.
  const double c = x > 0.0 ? (x < kNoiseMaxCell ? x : kNoiseMaxCell) : 0.0;
  // Floor, as c >= 0; through int64_t, whose conversion is one instruction on x86-64.
  const auto cell = static_cast<uint64_t>(static_cast<int64_t>(c));
  // The fraction may round up to 1 in float; the largest float below 1 is as near.
  const auto t = static_cast<float>(c - static_cast<double>(cell));
  return {cell, t < kNoiseBelowOne ? t : kNoiseBelowOne};
}

/// One channel's noise at `x` cells (>= 0) along stream `stream` of `key`. In [-1, 1].
inline float GradientNoise(uint64_t key, uint64_t stream, double x) {
  const NoiseCell at = SplitNoiseCell(x);
  const auto h0 = static_cast<uint32_t>(NoiseLatticeHash(key, stream, at.cell));
  const auto h1 = static_cast<uint32_t>(NoiseLatticeHash(key, stream, at.cell + 1));
  return NoiseInCell(NoiseGradient(h0, 0), NoiseGradient(h1, 0), at.t);
}

/// AddGradientNoise for up to 8 channels whose gradients are in one 32-bit half of the
/// hashes of the three lattice points `h0`, `h1`, `h2`. `t0` is the group's position in
/// cell h0.
template <int kCount>
inline void AddGradientNoiseLanes(uint32_t h0, uint32_t h1, uint32_t h2, float t0,
                                  const float* phase, float weight, float* sum) {
  static_assert(kCount >= 1 && kCount <= 8);
  // Each channel is in cell h0-h1 or h1-h2. Its hash halves are picked with a mask
  // (all ones in the second cell) instead of a branch, which GCC would not vectorise.
  const uint32_t h01 = h0 ^ h1;
  const uint32_t h12 = h1 ^ h2;
  ENLIVEN_NOISE_VECTOR_LOOP
  for (int k = 0; k < kCount; ++k) {
    // Below 2 even after rounding, as both terms are at most 1 - 2^-24.
    const float u = t0 + phase[k];
    const auto next = static_cast<int32_t>(u);  // 0 or 1
    const uint32_t mask = 0u - static_cast<uint32_t>(next);
    const float t = u - static_cast<float>(next);
    const float g0 = NoiseGradient(h0 ^ (h01 & mask), k);
    const float g1 = NoiseGradient(h1 ^ (h12 & mask), k);
    sum[k] += weight * NoiseInCell(g0, g1, t);
  }
}

/// The lattice hashes one noise group last read, kept in the controller's state: a group
/// stays in a cell for many frames (idle noise at its defaults for ~150 at 60 fps), so
/// most frames hash nothing. Filled on first use; the results are the same bits as
/// hashing every time (noise_test.cpp).
struct NoiseHashCache {
  /// Lattice cell of h[0]. At first one that neither it nor the next is a real cell
  /// (those stop at kNoiseMaxCell), so the first use hashes all three.
  uint64_t cell = ~uint64_t{0} - 1;
  uint64_t h[3] = {};            ///< Hashes of cells cell, cell + 1, cell + 2.
};

/// The hashes of cells at, at + 1, at + 2 of `stream` of `key`, from `cache` where it
/// holds them (moving on by one cell costs one hash).
inline const uint64_t* CachedLatticeHashes(NoiseHashCache& cache, uint64_t key, uint64_t stream,
                                           uint64_t at) {
  if (at != cache.cell) {
    if (at == cache.cell + 1) {
      cache.h[0] = cache.h[1];
      cache.h[1] = cache.h[2];
    } else {
      cache.h[0] = NoiseLatticeHash(key, stream, at);
      cache.h[1] = NoiseLatticeHash(key, stream, at + 1);
    }
    cache.h[2] = NoiseLatticeHash(key, stream, at + 2);
    cache.cell = at;
  }
  return cache.h;
}

/// GradientNoise with the hashes from `cache`.
inline float GradientNoise(NoiseHashCache& cache, uint64_t key, uint64_t stream, double x) {
  const NoiseCell at = SplitNoiseCell(x);
  const uint64_t* h = CachedLatticeHashes(cache, key, stream, at.cell);
  return NoiseInCell(NoiseGradient(static_cast<uint32_t>(h[0]), 0),
                     NoiseGradient(static_cast<uint32_t>(h[1]), 0), at.t);
}

/// Adds `weight` times the noise of `kCount` channels that move together into `sum`:
/// channel c reads stream `stream` of `key` at x + phase[c] cells, phase[c] in [0, 1)
/// (at most kNoiseBelowOne). With its own phase each channel crosses its lattice points
/// (where the noise is 0) at its own times, so no two pass through zero together,
/// although they share the hashes. Channel c takes gradient c % 8 of the low (c < 8) or
/// high half of the hashes; the result equals, to float rounding of x + phase[c], that
/// of NoiseInCell in channel c's own cell (noise_test.cpp).
template <int kCount>
inline void AddGradientNoiseHashed(uint64_t h0, uint64_t h1, uint64_t h2, const NoiseCell& at,
                                   const float* phase, float weight, float* sum) {
  static_assert(kCount >= 1 && kCount <= kNoiseChannelsPerHash);
  constexpr int kLow = kCount < 8 ? kCount : 8;
  AddGradientNoiseLanes<kLow>(static_cast<uint32_t>(h0), static_cast<uint32_t>(h1),
                              static_cast<uint32_t>(h2), at.t, phase, weight, sum);
  if constexpr (kCount > 8) {
    AddGradientNoiseLanes<kCount - 8>(
        static_cast<uint32_t>(h0 >> 32), static_cast<uint32_t>(h1 >> 32),
        static_cast<uint32_t>(h2 >> 32), at.t, phase + 8, weight, sum + 8);
  }
}

template <int kCount>
inline void AddGradientNoise(uint64_t key, uint64_t stream, double x, const float* phase,
                             float weight, float* sum) {
  const NoiseCell at = SplitNoiseCell(x);
  // With the phase, channel c is in cell `at.cell` or the next one: three lattice points.
  AddGradientNoiseHashed<kCount>(NoiseLatticeHash(key, stream, at.cell),
                                 NoiseLatticeHash(key, stream, at.cell + 1),
                                 NoiseLatticeHash(key, stream, at.cell + 2), at, phase, weight,
                                 sum);
}

/// AddGradientNoise with the hashes from `cache`.
template <int kCount>
inline void AddGradientNoise(NoiseHashCache& cache, uint64_t key, uint64_t stream, double x,
                             const float* phase, float weight, float* sum) {
  const NoiseCell at = SplitNoiseCell(x);
  const uint64_t* h = CachedLatticeHashes(cache, key, stream, at.cell);
  AddGradientNoiseHashed<kCount>(h[0], h[1], h[2], at, phase, weight, sum);
}

}  // namespace enliven::animation
