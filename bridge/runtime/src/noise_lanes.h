// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// noise.h's gradient noise on lanes across characters, for the passes that run a slow
// channel 8 characters at a time (idle_noise_pass.h, grip_pass.h): each character's lattice
// hashes kept in columns as the passes read them (a cache per hash group, as
// NoiseHashCache), and the noise of a group's channels computed one instruction per lane
// width, with the same float and integer operations as noise.h in the same order.

#include <cstdint>

#include "enliven/animation/noise.h"
#include "enliven/animation/simd_lanes.h"

namespace enliven::runtime::noise_lanes {

/// noise.h's CachedLatticeHashes on one lane's columns: `cell` is the cache's cell and
/// `hash` its three hashes as low and high 32-bit halves. Most runs stay in the cell and
/// return at once; the others go through a NoiseHashCache made of the columns.
template <int W>
void MoveCache(uint64_t& cell, uint32_t (&hash)[3][2][W], int lane, uint64_t key,
               uint64_t stream, uint64_t at) {
  if (at == cell) return;
  animation::NoiseHashCache cache;
  cache.cell = cell;
  for (int k = 0; k < 3; ++k)
    cache.h[k] = uint64_t{hash[k][0][lane]} | uint64_t{hash[k][1][lane]} << 32;
  animation::CachedLatticeHashes(cache, key, stream, at);
  cell = cache.cell;
  for (int k = 0; k < 3; ++k) {
    hash[k][0][lane] = static_cast<uint32_t>(cache.h[k]);
    hash[k][1][lane] = static_cast<uint32_t>(cache.h[k] >> 32);
  }
}

/// noise.h's NoiseGradient, on lanes: field k of each lane's hash half.
template <class L>
L Gradient(typename L::U half, int k) {
  using U = typename L::U;
  return L::FromInt(half & U::Set(animation::kNoiseGradientMask[k])) *
             L::Set(animation::kNoiseGradientScale[k]) +
         L::Set(animation::kNoiseGradientOffset[k]);
}

/// noise.h's NoiseInCell (with NoiseFade), on lanes.
template <class L>
L InCell(L g0, L g1, L t) {
  const L from_0 = g0 * t;
  const L from_1 = g1 * (t - L::Set(1.0f));
  const L fade = t * t * t * (t * (t * L::Set(6.0f) - L::Set(15.0f)) + L::Set(10.0f));
  return from_0 + fade * (from_1 - from_0);
}

/// noise.h's AddGradientNoiseHashed<count> on lanes [o, o + width) of a group whose
/// positions in their first cell are `t0` and hashes `hash`: channel c reads phase[c] and
/// adds weight times its noise into sum[c].
template <class L, int W>
void AddGroup(const float* t0, const uint32_t (&hash)[3][2][W], int o, const L* phase,
              int count, L weight, L* sum) {
  using U = typename L::U;
  const L at = L::Load(t0 + o);
  for (int half = 0; half * 8 < count; ++half) {
    const U h0 = U::Load(hash[0][half] + o);
    const U h1 = U::Load(hash[1][half] + o);
    const U h2 = U::Load(hash[2][half] + o);
    const U h01 = h0 ^ h1;
    const U h12 = h1 ^ h2;
    const int n = count - half * 8 < 8 ? count - half * 8 : 8;
    for (int k = 0; k < n; ++k) {
      const int c = half * 8 + k;
      // Each channel is in cell h0-h1 or h1-h2: the mask picks the second.
      const L u = at + phase[c];
      const U next = Truncate(u);  // 0 or 1
      const U mask = Negate(next);
      const L t = u - L::FromInt(next);
      const L g0 = Gradient<L>(h0 ^ (h01 & mask), k);
      const L g1 = Gradient<L>(h1 ^ (h12 & mask), k);
      sum[c] = sum[c] + weight * InCell(g0, g1, t);
    }
  }
}

/// noise.h's GradientNoise of one channel (no phase) at position t0 in the cell whose
/// hashes start `hash`.
template <class L, int W>
L Single(const float* t0, const uint32_t (&hash)[3][2][W], int o) {
  using U = typename L::U;
  return InCell(Gradient<L>(U::Load(hash[0][0] + o), 0), Gradient<L>(U::Load(hash[1][0] + o), 0),
                L::Load(t0 + o));
}

}  // namespace enliven::runtime::noise_lanes
