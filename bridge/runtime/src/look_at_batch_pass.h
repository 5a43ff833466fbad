// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// SolveLookAtBatch's pass (look_at_batch.h), written once over simd_lanes.h's lane type:
// W heads at a time, one instruction per operation, the same bits on every width (the
// AVX2 unit is built without FMA contraction). look_at_batch.cpp checks the settings and
// instantiates it for SSE2, look_at_batch_avx2.cpp for AVX2.

#include <algorithm>
#include <cstdint>
#include <limits>

#include "enliven/animation/fast_trig.h"
#include "enliven/animation/simd_lanes.h"
#include "enliven/runtime/look_at_batch.h"
#include "lane_math.h"

namespace enliven::runtime::look_at_pass {

using simd::And;
using simd::Not;
using namespace lane_math;  // NOLINT: the pass is written in its vocabulary

/// The settings as the pass reads them (checked and derived once per batch).
struct Constants {
  float forward[3], up[3], side[3];
  float yaw_min, yaw_max, pitch_up, pitch_down;
  float eye_yaw, eye_up, eye_down;  ///< The eyes' range.
  float eyes_only;                  ///< Shifts up to this are the eyes' alone.
  float settle;                     ///< The eyes' offset where the head stops.
  float min_distance;
};

template <class L>
struct Lanes {
  using M = typename L::Mask;
  static L K(float v) { return L::Set(v); }

  // Lanes [o, o + n) of the batch, n <= W. A full vector reads and writes the columns in
  // place; the last lanes of a batch that is not a multiple of W are solved on copies
  // padded with the batch's last head.
  static void Run(const Constants& c, const LookAtBatch& b, uint32_t o, int n) {
    constexpr int W = L::kWidth;
    const float* src[11] = {b.parent_rotation[0], b.parent_rotation[1], b.parent_rotation[2],
                            b.parent_rotation[3], b.head_position[0],   b.head_position[1],
                            b.head_position[2],   b.target[0],          b.target[1],
                            b.target[2],          b.fallback_yaw};
    float* dst[8] = {b.head_yaw,         b.head_pitch,       b.eye_yaw,
                     b.eye_pitch,        b.head_rotation[0], b.head_rotation[1],
                     b.head_rotation[2], b.head_rotation[3]};
    L in[11];
    for (int f = 0; f < 11; ++f) {
      if (src[f] == nullptr) {
        in[f] = L::Set(0.0f);
      } else if (n == W) {
        in[f] = L::Load(src[f] + o);
      } else {
        alignas(32) float pad[W];
        for (int l = 0; l < W; ++l) pad[l] = src[f][o + static_cast<uint32_t>(std::min(l, n - 1))];
        in[f] = L::Load(pad);
      }
    }
    L out[9];
    Solve(c, in, out);
    for (int f = 0; f < 8; ++f) {
      if (n == W) {
        out[f].Store(dst[f] + o);
      } else {
        alignas(32) float lanes[W];
        out[f].Store(lanes);
        for (int l = 0; l < n; ++l) dst[f][o + static_cast<uint32_t>(l)] = lanes[l];
      }
    }
    alignas(32) float flags[W];
    out[8].Store(flags);
    for (int l = 0; l < n; ++l) b.flags[o + l] = static_cast<uint8_t>(flags[l]);
  }

  // in: q w x y z, head xyz, target xyz, fallback yaw. out: head yaw, pitch, eye yaw,
  // pitch, rotation w x y z, flags (as a float).
  static void Solve(const Constants& c, const L (&in)[11], L (&out)[9]) {
    const L zero = K(0.0f);
    // The direction to the target in the parent's frame, times |q|^2: q* v q for any q,
    // (w^2 - u.u) v + 2 (u.v) u - 2 w (u x v). Angles and the ratios below do not depend
    // on the scale, so q is not normalised (a zero or non-finite one has no frame).
    const L qw = in[0];
    const V3<L> u{in[1], in[2], in[3]};
    const L uu = Dot(u, u);
    const L n2 = qw * qw + uu;
    const M q_ok = And(n2 > K(1e-12f), K(std::numeric_limits<float>::max()) >= n2);
    const V3<L> v = Sub(V3<L>{in[7], in[8], in[9]}, V3<L>{in[4], in[5], in[6]});
    const V3<L> d = Sub(Add(Scale(qw * qw - uu, v), Scale(K(2.0f) * Dot(u, v), u)),
                        Scale(K(2.0f) * qw, Cross(u, v)));
    // Distances squared, scaled by |q|^4 like d's. (NaN fails both compares: a non-finite
    // input is degenerate too.)
    const L distance2 = Dot(d, d);
    const L min_d = K(c.min_distance) * n2;
    const M ok = And(
        q_ok, And(distance2 >= min_d * min_d, K(std::numeric_limits<float>::max()) >= distance2));
    const V3<L> side{K(c.side[0]), K(c.side[1]), K(c.side[2])};
    const V3<L> up{K(c.up[0]), K(c.up[1]), K(c.up[2])};
    const L x = Dot(d, side);
    const L y = Dot(d, up);
    const L z = Dot(d, V3<L>{K(c.forward[0]), K(c.forward[1]), K(c.forward[2])});
    const L horizontal2 = x * x + z * z;
    const L horizontal = Sqrt(horizontal2);
    // horizontal <= 1e-6 distance, as SolveLookAtYawPitch's kVerticalRatio.
    const M vertical = And(ok, K(1e-12f) * distance2 >= horizontal2);
    const L fb_in = in[10];
    const L fallback = Select(K(std::numeric_limits<float>::max()) >= Abs(fb_in), fb_in, zero);
    const L u_yaw = Select(And(ok, Not(vertical)), animation::Atan2Fast(x, z), fallback);
    const L u_pitch = Select(ok, animation::Atan2Fast(y, horizontal), zero);

    // The head: nothing for an eyes-only shift, else all but the eyes' settled offset on
    // each axis, within its limits.
    const M eyes_only = K(c.eyes_only * c.eyes_only) >= u_yaw * u_yaw + u_pitch * u_pitch;
    const L settle = K(c.settle);
    const L head_yaw = Select(
        eyes_only, zero, Clamp(u_yaw - Clamp(u_yaw, -settle, settle), K(c.yaw_min), K(c.yaw_max)));
    const L head_pitch =
        Select(eyes_only, zero,
               Clamp(u_pitch - Clamp(u_pitch, -settle, settle), K(-c.pitch_down), K(c.pitch_up)));
    // The eyes: the rest, within their range.
    const L eye_yaw_wanted = u_yaw - head_yaw, eye_pitch_wanted = u_pitch - head_pitch;
    const L eye_yaw = Clamp(eye_yaw_wanted, K(-c.eye_yaw), K(c.eye_yaw));
    const L eye_pitch = Clamp(eye_pitch_wanted, K(-c.eye_down), K(c.eye_up));

    // Flags.
    const M reachable = And(ok, And(And(u_yaw >= K(c.yaw_min), K(c.yaw_max) >= u_yaw),
                                    And(u_pitch >= K(-c.pitch_down), K(c.pitch_up) >= u_pitch)));
    const M eyes_reach =
        And(And(eye_yaw_wanted >= K(-c.eye_yaw), K(c.eye_yaw) >= eye_yaw_wanted),
            And(eye_pitch_wanted >= K(-c.eye_down), K(c.eye_up) >= eye_pitch_wanted));
    const L flags = Select(reachable, K(1.0f), zero) + Select(And(ok, eyes_reach), K(2.0f), zero) +
                    Select(vertical, K(4.0f), zero) + Select(ok, zero, K(8.0f));

    // The head's rotation: angleAxis(yaw, up) * angleAxis(-pitch, side).
    const Q<L> rotation = YawPitchRotation(head_yaw, head_pitch, up, side);
    out[0] = head_yaw;
    out[1] = head_pitch;
    out[2] = eye_yaw;
    out[3] = eye_pitch;
    out[4] = rotation.w;
    out[5] = rotation.x;
    out[6] = rotation.y;
    out[7] = rotation.z;
    out[8] = flags;
  }
};

/// Heads [0, count) of `b`.
template <class L>
void Batch(const Constants& c, const LookAtBatch& b) {
  constexpr uint32_t W = L::kWidth;
  uint32_t o = 0;
  for (; o + W <= b.count; o += W) Lanes<L>::Run(c, b, o, static_cast<int>(W));
  if (o < b.count) Lanes<L>::Run(c, b, o, static_cast<int>(b.count - o));
}

}  // namespace enliven::runtime::look_at_pass
