// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Keyed blend curves (Unity's AnimationCurve, Unreal's FRichCurve): one input value, such
// as the effective arousal, mapped to one output value, such as a blink-rate factor.
// Keys are edited as CurveKey and compiled once into an immutable Curve, a fixed-size
// plain value (no heap, trivially copyable) so that a game can hold thousands of them.

#include <cstdint>
#include <limits>
#include <span>
#include <string>

namespace enliven::mood {

/// Most keys in one curve. 16 knots fill one cache line of floats, so the segment search
/// is a fixed 16-wide compare-and-count.
inline constexpr int kMaxCurveKeys = 16;

/// How the segment that starts at a key runs to the next key.
enum class CurveInterpolation : uint8_t {
  kConstant,  ///< Holds this key's y up to (not including) the next key's x.
  kLinear,    ///< Straight line to the next key.
  kHermite,   ///< Cubic Hermite: this key's out_tangent, the next key's in_tangent.
};

/// One editable key. Tangents are slopes in output units per input unit (dy/dx), as in
/// Unity and Unreal; they only matter next to a Hermite segment.
struct CurveKey {
  float x = 0.0f;            ///< Input value. Strictly increasing from key to key. [Limit: finite]
  float y = 0.0f;            ///< Output value at x. [Limit: finite]
  float in_tangent = 0.0f;   ///< Slope arriving at this key. [Limit: finite]
  float out_tangent = 0.0f;  ///< Slope leaving this key. [Limit: finite]
  /// Of the segment that starts here (the last key's is unused).
  CurveInterpolation interpolation = CurveInterpolation::kLinear;
};

enum class CurveErrorKind : uint8_t {
  kNone,
  kNoKeys,            ///< Zero keys.
  kTooManyKeys,       ///< More than kMaxCurveKeys.
  kNotFinite,         ///< A NaN or infinite x, y or tangent.
  kNotIncreasing,     ///< x not greater than the previous key's x.
  kBadInterpolation,  ///< Not a CurveInterpolation value.
  kOverflow,          ///< The segment's polynomial would not fit in a float.
  kBadRange,          ///< Output clamp with min > max or a NaN bound.
};

/// Why keys were refused (Compile is offline, so the message may allocate).
struct CurveError {
  int32_t key = -1;  ///< Offending key index; -1 for the key set or the output range.
  CurveErrorKind kind = CurveErrorKind::kNone;
  /// One line, e.g. "key 3: x 0.5 is not greater than the previous key's x 0.5".
  std::string message;
};

/// A compiled curve. Every segment is a cubic in its local parameter t in [0, 1], whatever
/// its interpolation, so that evaluation is one formula. The default curve is the
/// constant 0.
class Curve {
 public:
  Curve();

  /// Checks `keys` (1..kMaxCurveKeys, all fields finite, x strictly increasing) and
  /// compiles them into `out`. On failure returns false, leaves `out` untouched and fills
  /// `error` (which may be null).
  static bool Compile(std::span<const CurveKey> keys, Curve* out, CurveError* error);
  /// Same, with every output clamped to [output_min, output_max] (infinite bounds allowed).
  static bool Compile(std::span<const CurveKey> keys, float output_min, float output_max,
                      Curve* out, CurveError* error);

  /// y = v everywhere. A non-finite v gives the constant 0.
  static Curve Constant(float v);
  /// The line through (x0, y0) and (x1, y1), held flat outside [x0, x1]. Non-finite values
  /// or x1 <= x0 give the constant 0.
  static Curve Linear(float x0, float y0, float x1, float y1);

  /// The curve at x. Below the first key it holds the first key's y, above the last key
  /// the last key's y; NaN reads as the first key's x (so returns its y, clamped). Never
  /// NaN or infinite. Branch-free, no allocation: safe to call from per-frame code.
  float Evaluate(float x) const;
  /// Evaluate at four x at once (four characters on one curve), bit for bit the same: y[k]
  /// = Evaluate(x[k]). Curves of up to 4 keys run as one SSE2 vector; longer ones per x.
  void Evaluate4(const float* x, float* y) const;

  int key_count() const { return key_count_; }
  float x_min() const { return knot_[0]; }
  float x_max() const { return knot_[key_count_ - 1]; }
  float output_min() const { return output_min_; }
  float output_max() const { return output_max_; }

 private:
  void Evaluate4Lanes(const float* x, float* y) const;  // SSE2, key_count_ <= 4
  // knot_[i] is key i's x, padded with +inf so that counting knots <= x over the whole
  // array finds the segment. Segment key_count_ - 1 is the flat one at the last key.
  alignas(64) float knot_[kMaxCurveKeys];
  float inv_width_[kMaxCurveKeys];  // 1 / (x[i+1] - x[i]); 0 for the last key.
  float coeff_[kMaxCurveKeys][4];   // y = c0 + t (c1 + t (c2 + t c3)).
  float output_min_ = -std::numeric_limits<float>::infinity();
  float output_max_ = std::numeric_limits<float>::infinity();
  int32_t key_count_ = 1;
};

}  // namespace enliven::mood
