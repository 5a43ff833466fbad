// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A portable seeded generator with hand-written distributions. The std:: distributions
// are implementation-defined and differ between standard libraries, which would break
// the promise that the same seed gives the same pose everywhere (docs/determinism.md).

#include <cstdint>

#include <pcg_random.hpp>

namespace enliven::animation {

/// pcg-cpp's pcg32 (O'Neill 2014), whose output sequence is specified and portable. Its
/// 16-byte state sits inline in each controller's per-character state, so characters and
/// controllers never share a stream: adding a controller never shifts another's draws.
struct Random {
  pcg32 engine;

  /// `stream` selects one of 2^63 independent sequences.
  static Random Make(uint64_t seed, uint64_t stream) { return Random{pcg32(seed, stream)}; }

  uint32_t NextU32();
  /// Uniform in [0, 1) with 24 random bits (exact in float).
  float Uniform();
  float Uniform(float lo, float hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal by Box-Muller on two draws.
  float Normal();
  /// Log-normal with the given mean and coefficient of variation (sd / mean).
  float LogNormalMeanCv(float mean, float cv);
};

/// Mixes a 64-bit value (splitmix64 finaliser), to turn consecutive ids into seeds.
uint64_t MixSeed(uint64_t x);

}  // namespace enliven::animation
