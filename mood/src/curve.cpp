// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/mood/curve.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cmath>
#include <cstdio>
#include <type_traits>

namespace enliven::mood {
namespace {

static_assert(std::is_trivially_copyable_v<Curve>, "a Curve is a plain value, copied freely");

constexpr float kInf = std::numeric_limits<float>::infinity();
// Horner's partial sums are bounded by the sum of |coefficients| for t in [0, 1]; keeping
// that sum well under FLT_MAX (3.4e38) means no evaluation can overflow to inf, and so no
// inf - inf can ever make a NaN.
constexpr double kMaxCoefficientSum = 1e38;

bool Fail(CurveError* error, int key, CurveErrorKind kind, const char* format, double a = 0.0,
          double b = 0.0) {
  if (error != nullptr) {
    char text[160];
    std::snprintf(text, sizeof(text), format, a, b);
    error->key = key;
    error->kind = kind;
    error->message = key >= 0 ? "key " + std::to_string(key) + ": " + text : text;
  }
  return false;
}

bool ValidInterpolation(CurveInterpolation i) {
  return i == CurveInterpolation::kConstant || i == CurveInterpolation::kLinear ||
         i == CurveInterpolation::kHermite;
}

}  // namespace

Curve::Curve() {
  for (int i = 0; i < kMaxCurveKeys; ++i) {
    knot_[i] = i == 0 ? 0.0f : kInf;
    inv_width_[i] = 0.0f;
    for (float& c : coeff_[i]) c = 0.0f;
  }
}

bool Curve::Compile(std::span<const CurveKey> keys, Curve* out, CurveError* error) {
  return Compile(keys, -kInf, kInf, out, error);
}

bool Curve::Compile(std::span<const CurveKey> keys, float output_min, float output_max, Curve* out,
                    CurveError* error) {
  if (keys.empty()) return Fail(error, -1, CurveErrorKind::kNoKeys, "a curve needs 1 key or more");
  if (keys.size() > static_cast<size_t>(kMaxCurveKeys)) {
    return Fail(error, -1, CurveErrorKind::kTooManyKeys, "%g keys, at most %g",
                static_cast<double>(keys.size()), kMaxCurveKeys);
  }
  if (!(output_min <= output_max)) {
    return Fail(error, -1, CurveErrorKind::kBadRange, "output range [%g, %g] is empty or NaN",
                output_min, output_max);
  }
  const int n = static_cast<int>(keys.size());
  for (int i = 0; i < n; ++i) {
    const CurveKey& k = keys[i];
    if (!std::isfinite(k.x) || !std::isfinite(k.y)) {
      return Fail(error, i, CurveErrorKind::kNotFinite, "x %g, y %g: both must be finite", k.x,
                  k.y);
    }
    if (!std::isfinite(k.in_tangent) || !std::isfinite(k.out_tangent)) {
      return Fail(error, i, CurveErrorKind::kNotFinite,
                  "tangents in %g, out %g: both must be finite", k.in_tangent, k.out_tangent);
    }
    if (!ValidInterpolation(k.interpolation)) {
      return Fail(error, i, CurveErrorKind::kBadInterpolation,
                  "interpolation %g is not constant (0), linear (1) or hermite (2)",
                  static_cast<double>(k.interpolation));
    }
    if (i > 0 && !(k.x > keys[i - 1].x)) {
      return Fail(error, i, CurveErrorKind::kNotIncreasing,
                  "x %g is not greater than the previous key's x %g", k.x, keys[i - 1].x);
    }
  }

  Curve c;
  for (int i = 0; i < n; ++i) {
    const CurveKey& k0 = keys[i];
    c.knot_[i] = k0.x;
    double q[4] = {k0.y, 0.0, 0.0, 0.0};
    if (i + 1 < n) {
      const CurveKey& k1 = keys[i + 1];
      // In double: the difference of two finite floats always fits, its reciprocal as a
      // float may not (keys a denormal apart), which is refused below.
      const double h = double{k1.x} - double{k0.x};
      const double y0 = k0.y, y1 = k1.y;
      if (k0.interpolation == CurveInterpolation::kLinear) {
        q[1] = y1 - y0;
      } else if (k0.interpolation == CurveInterpolation::kHermite) {
        // Cubic Hermite basis expanded in t; the tangents become slopes per unit t.
        const double m0 = double{k0.out_tangent} * h, m1 = double{k1.in_tangent} * h;
        q[1] = m0;
        q[2] = -3.0 * y0 - 2.0 * m0 + 3.0 * y1 - m1;
        q[3] = 2.0 * y0 + m0 - 2.0 * y1 + m1;
      }
      const double inv_h = 1.0 / h;
      if (!(inv_h <= double{std::numeric_limits<float>::max()})) {
        return Fail(error, i, CurveErrorKind::kOverflow,
                    "x %g and the next key's x %g are too close to divide by", k0.x, k1.x);
      }
      c.inv_width_[i] = static_cast<float>(inv_h);
    }
    const double sum = std::fabs(q[0]) + std::fabs(q[1]) + std::fabs(q[2]) + std::fabs(q[3]);
    if (!(sum <= kMaxCoefficientSum)) {
      return Fail(error, i, CurveErrorKind::kOverflow,
                  "segment from x %g reaches beyond +-%g (values or tangents too large)", k0.x,
                  kMaxCoefficientSum);
    }
    for (int j = 0; j < 4; ++j) c.coeff_[i][j] = static_cast<float>(q[j]);
  }
  c.key_count_ = n;
  c.output_min_ = output_min;
  c.output_max_ = output_max;
  *out = c;
  if (error != nullptr) *error = CurveError{};
  return true;
}

Curve Curve::Constant(float v) {
  Curve c;
  const CurveKey key{0.0f, v};
  Compile(std::span(&key, 1), &c, nullptr);
  return c;
}

Curve Curve::Linear(float x0, float y0, float x1, float y1) {
  Curve c;
  const CurveKey keys[2] = {{x0, y0}, {x1, y1}};
  Compile(keys, &c, nullptr);
  return c;
}

float Curve::Evaluate(float x) const {
  // Selects, not std::clamp: every comparison with NaN is false, so NaN lands on the
  // first knot, and the compiler emits min/max instructions rather than branches.
  const float lo = knot_[0];
  const float hi = knot_[key_count_ - 1];
  float u = x > lo ? x : lo;
  u = u < hi ? u : hi;
  // u >= knot_[0], so count >= 1; the +inf padding never counts. A fixed trip count of
  // compares vectorises, where a binary search would branch unpredictably per character.
  // Most curves have 2-4 keys (the default profile's are lines): their first four knots
  // hold every one that can count, in one vector compare instead of four.
  int count = 0;
  if (key_count_ <= 4) {
    for (int i = 0; i < 4; ++i) count += knot_[i] <= u ? 1 : 0;
  } else {
    for (int i = 0; i < kMaxCurveKeys; ++i) count += knot_[i] <= u ? 1 : 0;
  }
  const int s = count - 1;
  float t = (u - knot_[s]) * inv_width_[s];
  t = t < 1.0f ? t : 1.0f;  // Rounding of 1 / width may land a hair past the next key.
  const float* q = coeff_[s];
  float y = q[0] + t * (q[1] + t * (q[2] + t * q[3]));
  y = y > output_min_ ? y : output_min_;
  y = y < output_max_ ? y : output_max_;
  return y;
}

void Curve::Evaluate4(const float* x, float* y) const {
#if defined(__SSE2__)
  // Longer curves one x at a time: the vector path's selects grow with the keys (it would
  // give the same bits at any count).
  if (key_count_ <= 4) {
    Evaluate4Lanes(x, y);
    return;
  }
#endif
  for (int k = 0; k < 4; ++k) y[k] = Evaluate(x[k]);
}

#if defined(__SSE2__)
void Curve::Evaluate4Lanes(const float* x, float* y) const {
  // Evaluate's steps in the same order on four lanes, with the same bits, NaN and signed
  // zeros included: its a > b ? a : b is maxps(a, b) and a < b ? a : b minps(a, b) (each
  // returns its second operand when the compare fails), other ternaries are selects.
  auto select = [](__m128 mask, __m128 a, __m128 b) {
    return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
  };
  const int last = key_count_ - 1;
  const __m128 lo = _mm_set1_ps(knot_[0]);
  const __m128 hi = _mm_set1_ps(knot_[last]);
  __m128 u = _mm_loadu_ps(x);
  u = _mm_min_ps(_mm_max_ps(u, lo), hi);
  // The segment's knot, width and coefficients among those before the last key: knots
  // increase, so each key whose knot is <= u overrides the one before. (A line, the most
  // common curve, has only segment 0.)
  __m128 knot = lo;
  __m128 inv_width = _mm_set1_ps(inv_width_[0]);
  __m128 q[4];
  for (int c = 0; c < 4; ++c) q[c] = _mm_set1_ps(coeff_[0][c]);
  for (int s = 1; s < last; ++s) {
    const __m128 k = _mm_set1_ps(knot_[s]);
    const __m128 in = _mm_cmple_ps(k, u);
    knot = select(in, k, knot);
    inv_width = select(in, _mm_set1_ps(inv_width_[s]), inv_width);
    for (int c = 0; c < 4; ++c) q[c] = select(in, _mm_set1_ps(coeff_[s][c]), q[c]);
  }
  const __m128 one = _mm_set1_ps(1.0f);
  __m128 t = _mm_mul_ps(_mm_sub_ps(u, knot), inv_width);
  t = _mm_min_ps(t, one);
  __m128 v = _mm_add_ps(q[2], _mm_mul_ps(t, q[3]));
  v = _mm_add_ps(q[1], _mm_mul_ps(t, v));
  v = _mm_add_ps(q[0], _mm_mul_ps(t, v));
  // At the last key (u clamped onto it) Evaluate takes the flat segment with t = +0: its
  // polynomial at 0, computed as Evaluate does.
  const float* f = coeff_[last];
  const float t0 = (knot_[last] - knot_[last]) * inv_width_[last];
  const float flat = f[0] + t0 * (f[1] + t0 * (f[2] + t0 * f[3]));
  v = select(_mm_cmple_ps(hi, u), _mm_set1_ps(flat), v);
  const __m128 out_lo = _mm_set1_ps(output_min_);
  const __m128 out_hi = _mm_set1_ps(output_max_);
  v = _mm_min_ps(_mm_max_ps(v, out_lo), out_hi);
  _mm_storeu_ps(y, v);
}
#endif

}  // namespace enliven::mood
