// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Polynomial sin/cos/atan2 for the per-frame pose passes, where libm's versions cost most
// of the pass (each is a function call with range reduction for arguments that never
// need it). Angles here stay within a known range, so a short series is exact to float
// rounding. Not for offline code: use <cmath> there.

#include "enliven/animation/simd_lanes.h"

namespace enliven::animation {

/// sin and cos of x for |x| <= 1.6 rad (half-angles of any joint rotation up to 180 deg).
/// Taylor series to x^11 / x^12: error under 3e-7 over the whole range. On any lane type of
/// simd_lanes.h (the runtime's passes run it on 4 or 8 characters at once), with the same
/// bits per lane as on floats.
template <class L>
void SinCosSmall(L x, L* s, L* c) {
  const auto k = [](float v) { return L::Set(v); };
  const L x2 = x * x;
  *s = x * (k(1.0f) -
            x2 * (k(1.0f / 6.0f) -
                  x2 * (k(1.0f / 120.0f) -
                        x2 * (k(1.0f / 5040.0f) -
                              x2 * (k(1.0f / 362880.0f) - x2 * k(1.0f / 39916800.0f))))));
  *c = k(1.0f) -
       x2 * (k(0.5f) -
             x2 * (k(1.0f / 24.0f) -
                   x2 * (k(1.0f / 720.0f) -
                         x2 * (k(1.0f / 40320.0f) -
                               x2 * (k(1.0f / 3628800.0f) - x2 * k(1.0f / 479001600.0f))))));
}
/// sin and cos of x for |x| <= 1 rad (half a finger curl: curls stay under 115 degrees).
/// Taylor series to x^7 / x^8: error under 1e-6, for the fingers' 30 joints per character,
/// where std::sin and std::cos cost most of their pass.
template <class L>
void SinCosHalfCurl(L x, L* s, L* c) {
  const auto k = [](float v) { return L::Set(v); };
  const L x2 = x * x;
  *s = x * (k(1.0f) - x2 * (k(1.0f / 6.0f) - x2 * (k(1.0f / 120.0f) - x2 * k(1.0f / 5040.0f))));
  *c = k(1.0f) -
       x2 * (k(0.5f) - x2 * (k(1.0f / 24.0f) - x2 * (k(1.0f / 720.0f) - x2 * k(1.0f / 40320.0f))));
}

inline void SinCosHalfCurl(float x, float* s, float* c) {
  simd::F1 s1, c1;
  SinCosHalfCurl(simd::F1{x}, &s1, &c1);
  *s = s1.v;
  *c = c1.v;
}
inline void SinCosSmall(float x, float* s, float* c) {
  simd::F1 s1, c1;
  SinCosSmall(simd::F1{x}, &s1, &c1);
  *s = s1.v;
  *c = c1.v;
}

/// atan2(y, x) over the whole plane, error under 1e-5 rad (6e-4 deg; fast_trig_test
/// measures it): a degree-11 odd minimax polynomial for atan on [0, 1] after folding the
/// plane by octant. atan2(0, 0) returns 0. On any lane type, like SinCosSmall.
template <class L>
L Atan2Fast(L y, L x) {
  const auto k = [](float v) { return L::Set(v); };
  const L ax = Abs(x), ay = Abs(y);
  const auto x_wider = ax > ay;
  const L hi = Select(x_wider, ax, ay);
  const L lo = Select(x_wider, ay, ax);
  const L t = Select(hi > k(0.0f), lo / hi, k(0.0f));
  const L t2 = t * t;
  L a = t * (k(0.99997726f) +
             t2 * (k(-0.33262347f) +
                   t2 * (k(0.19354346f) +
                         t2 * (k(-0.11643287f) + t2 * (k(0.05265332f) - t2 * k(0.01172120f))))));
  a = Select(ay > ax, k(1.57079633f) - a, a);
  a = Select(x < k(0.0f), k(3.14159265f) - a, a);
  return Select(y < k(0.0f), -a, a);
}
inline float Atan2Fast(float y, float x) { return Atan2Fast(simd::F1{y}, simd::F1{x}).v; }

}  // namespace enliven::animation
