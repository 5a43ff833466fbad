// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The gaze stage's pose pass (its step 4) for a block of up to 8 characters at once: neck
// and head rotations with their idle noise, vergence, each eye's aim from where it now is,
// the lid-eye coupling and whether the gaze is on its target. The stage gathers each
// character's inputs into the block's columns, the pass computes every lane with one
// instruction per operation (simd_lanes.h), and the stage scatters the results into the
// pose and the gaze frame. Written once over the lane type, it gives the scalar code's
// bits on every width: each step below is the same float operation, in the same order,
// as glm's quaternion and vector functions, fast_trig.h's polynomials and pose_math.h's
// SmallRotation.

#include <cstdint>

#include "enliven/animation/fast_trig.h"
#include "enliven/animation/simd_lanes.h"
#include "enliven/runtime/gaze_eyes.h"
#include "lane_math.h"

namespace enliven::runtime {

/// One block's columns (lane l is the block's l-th character).
struct alignas(32) GazePoseBlock {
  static constexpr int W = kGazeBlock;
  // The eye-head job's joints, rad.
  float neck_yaw[W], neck_pitch[W], head_yaw[W], head_pitch[W], gaze_yaw[W], gaze_pitch[W];
  float noise_scale[W];                 ///< Idle noise on neck and head is scaled by this.
  float neck_noise[3][W], head_noise[3][W];  ///< Each bone's noise, rad, in its own frame.
  float parent_rotation[4][W];          ///< w x y z: P's rotation in model space.
  float facing_forward[3][W], facing_up[3][W];  ///< Model-space facing.
  float neck_pivot[3][W], head_pivot[3][W], eye[2][3][W], eye_mid[3][W];  ///< Rest, in P.
  float half_ipd[W];
  float goal_distance[W];  ///< Where the eyes should converge.
  float target_p[3][W];    ///< The target in P (lanes that can be on target).
  float frame[4][4][W];    ///< Per joint w x y z (read only for lanes that are not plain).
  uint8_t neck_bound[W], head_bound[W], eye_bones[W], plain[W], can_be_on_target[W];
  // Results.
  float rotation[4][4][W];  ///< Bone-local offsets per joint (gaze_binding.h), w x y z.
  float on_target[W];  ///< 1 when the gaze is on the target, else 0.
};


/// The settings the pass reads, the same for every lane.
struct GazePoseConstants {
  float vergence_step;  ///< Largest vergence change this frame, rad.
  float eye_range_max;
  float max_eye_step;   ///< Largest change of one eye's aim this frame, rad.
  float lid_follow_down, eye_pitch_down_limit, lid_follow_up, eye_pitch_up_limit;
  float cos_on_target;  ///< cos of the on-target tolerance.
  uint8_t any_frames;   ///< Some lane is not plain: the frame conjugations are needed.
};

/// Runs the pass on all 8 lanes of `b` and their eyes `e` with the widest lanes this CPU
/// has (the AVX2 build when there is one and the CPU supports it, else SSE2, else one lane
/// at a time; the environment variable ENLIVEN_SIMD=sse2 keeps SSE2). Every width gives
/// the same bits.
void RunGazePosePass(GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c);

/// The same on lanes of one width: 1 (plain floats), 4 (SSE2) or 8 (AVX2), for the tests
/// that compare them. False, and nothing done, when this build or CPU lacks that width.
bool RunGazePosePassOn(int width, GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c);

namespace gaze_pass {

using animation::Atan2Fast;
using animation::SinCosSmall;
using simd::And;
using namespace lane_math;  // NOLINT: the pass is written in its vocabulary

template <class L>
V3<L> Load3(const float (&a)[3][kGazeBlock], int o) {
  return {L::Load(a[0] + o), L::Load(a[1] + o), L::Load(a[2] + o)};
}
template <class L>
void Store3(const V3<L>& v, float (&a)[3][kGazeBlock], int o) {
  v.x.Store(a[0] + o);
  v.y.Store(a[1] + o);
  v.z.Store(a[2] + o);
}
template <class L>
Q<L> Load4(const float (&a)[4][kGazeBlock], int o) {
  return {L::Load(a[0] + o), L::Load(a[1] + o), L::Load(a[2] + o), L::Load(a[3] + o)};
}
template <class L>
void Store4(const Q<L>& q, float (&a)[4][kGazeBlock], int o) {
  q.w.Store(a[0] + o);
  q.x.Store(a[1] + o);
  q.y.Store(a[2] + o);
  q.z.Store(a[3] + o);
}

/// Lanes [o, o + L::kWidth) of the block. The steps and their order are GazeStage::Run's
/// scalar pass, which this replaced (see the comments there for why each is done).
template <class L>
void Lanes(GazePoseBlock& b, GazeEyeBlock& eyes, const GazePoseConstants& c, int o) {
  using M = typename L::Mask;
  const auto k = [](float v) { return L::Set(v); };
  const M plain = L::MaskFrom(b.plain + o);
  auto to_p = [&](int j, const Q<L>& q) {
    if (!c.any_frames) return q;
    const Q<L> f = Load4<L>(b.frame[j], o);
    return Select<L>(plain, q, Mul(Mul(f, q), Conj(f)));
  };
  auto to_bone = [&](int j, const Q<L>& q) {
    if (!c.any_frames) return q;
    const Q<L> f = Load4<L>(b.frame[j], o);
    return Select<L>(plain, q, Mul(Mul(Conj(f), q), f));
  };

  // The facing in P.
  const Q<L> to_p_rot = Conj(Load4<L>(b.parent_rotation, o));
  const V3<L> forward = Rotate(to_p_rot, Load3<L>(b.facing_forward, o));
  const V3<L> up = Rotate(to_p_rot, Load3<L>(b.facing_up, o));
  const V3<L> side = Cross(up, forward);

  // Neck and head with their noise.
  const L ns = L::Load(b.noise_scale + o);
  const V3<L> nn = Load3<L>(b.neck_noise, o), hn = Load3<L>(b.head_noise, o);
  const Q<L> neck_noise = SmallRotation(ns * nn.x, ns * nn.y, ns * nn.z);
  const Q<L> head_noise = SmallRotation(ns * hn.x, ns * hn.y, ns * hn.z);
  const Q<L> qn = Mul(YawPitchRotation(L::Load(b.neck_yaw + o), L::Load(b.neck_pitch + o), up, side),
                      to_p(0, neck_noise));
  const Q<L> qh = Mul(YawPitchRotation(L::Load(b.head_yaw + o), L::Load(b.head_pitch + o), up, side),
                      to_p(1, head_noise));
  const Q<L> identity{k(1.0f), k(0.0f), k(0.0f), k(0.0f)};
  const M neck_bound = L::MaskFrom(b.neck_bound + o);
  const M head_bound = L::MaskFrom(b.head_bound + o);
  const Q<L> qnh = Mul(qn, qh);
  const Q<L> neck_applied = Select<L>(neck_bound, qn, identity);
  const Q<L> head_total = Select<L>(head_bound, qnh, neck_applied);
  Store4(to_bone(0, qn), b.rotation[0], o);
  Store4(to_bone(1, Select<L>(neck_bound, qh, qnh)), b.rotation[1], o);

  // Vergence and the fixation point.
  const L half_ipd = L::Load(b.half_ipd + o);
  const L goal_distance = L::Load(b.goal_distance + o);
  const L goal_vergence = k(2.0f) * Atan2Fast(half_ipd, goal_distance);
  L vergence = L::Load(eyes.vergence + o);
  vergence = vergence + Clamp(goal_vergence - vergence, k(-c.vergence_step), k(c.vergence_step));
  vergence.Store(eyes.vergence + o);
  const L fixation =
      Select(vergence > k(1e-6f), half_ipd / TanSmall(k(0.5f) * vergence), goal_distance);
  const V3<L> gaze_p = YawPitchDirection(L::Load(b.gaze_yaw + o), L::Load(b.gaze_pitch + o),
                                         forward, up, side);
  const V3<L> eye_mid_rest = Load3<L>(b.eye_mid, o);
  const V3<L> fixation_point = Add(eye_mid_rest, Scale(fixation, gaze_p));

  // Each eye from where it now is.
  const V3<L> neck_pivot = Load3<L>(b.neck_pivot, o);
  const V3<L> head_pivot_rest = Load3<L>(b.head_pivot, o);
  const V3<L> head_pivot = Add(neck_pivot, Rotate(neck_applied, Sub(head_pivot_rest, neck_pivot)));
  const Q<L> to_head = Conj(head_total);
  V3<L> looked{k(0.0f), k(0.0f), k(0.0f)};
  V3<L> eye_mid{k(0.0f), k(0.0f), k(0.0f)};
  const M eye_bones = L::MaskFrom(b.eye_bones + o);
  const L range = k(c.eye_range_max), neg_range = k(-c.eye_range_max);
  const L max_step = k(c.max_eye_step);
  for (int e = 0; e < 2; ++e) {
    const V3<L> eye = Add(head_pivot, Rotate(head_total, Sub(Load3<L>(b.eye[e], o), head_pivot_rest)));
    eye_mid = Add(eye_mid, Scale(k(0.5f), eye));
    const V3<L> v = Rotate(to_head, Sub(fixation_point, eye));
    const L x = Dot(v, side), y = Dot(v, up), z = Dot(v, forward);
    L yaw = Clamp(Atan2Fast(x, z), neg_range, range);
    L pitch = Clamp(Atan2Fast(y, Sqrt(x * x + z * z)), neg_range, range);
    const L prev_yaw = L::Load(eyes.eye_yaw[e] + o), prev_pitch = L::Load(eyes.eye_pitch[e] + o);
    const L dy = yaw - prev_yaw, dp = pitch - prev_pitch;
    const L moved = Sqrt(dy * dy + dp * dp);
    const M too_far = moved > max_step;
    const L keep = max_step / moved;
    yaw = Select(too_far, prev_yaw + keep * dy, yaw);
    pitch = Select(too_far, prev_pitch + keep * dp, pitch);
    yaw.Store(eyes.eye_yaw[e] + o);
    pitch.Store(eyes.eye_pitch[e] + o);
    const Q<L> eye_rot = YawPitchRotation(yaw, pitch, up, side);
    looked = Add(looked, Rotate(head_total, Rotate(eye_rot, forward)));
    Store4(Select<L>(eye_bones, to_bone(2 + e, eye_rot), identity), b.rotation[2 + e], o);
    (k(c.lid_follow_down) * Clamp(-pitch / k(c.eye_pitch_down_limit), k(0.0f), k(1.0f)))
        .Store(eyes.lid_down[e] + o);
    (k(c.lid_follow_up) * Clamp(pitch / k(c.eye_pitch_up_limit), k(0.0f), k(1.0f)))
        .Store(eyes.lid_up[e] + o);
  }
  // glm::normalize: v * (1 / sqrt(dot(v, v))).
  const V3<L> direction = Scale(k(1.0f) / Sqrt(Dot(looked, looked)), looked);
  Store3(direction, eyes.direction, o);
  Store3(eye_mid, eyes.eye_mid_now, o);
  const V3<L> to_target = Sub(Load3<L>(b.target_p, o), eye_mid);
  const V3<L> to_target_unit = Scale(k(1.0f) / Sqrt(Dot(to_target, to_target)), to_target);
  const M on = And(L::MaskFrom(b.can_be_on_target + o),
                   Dot(direction, to_target_unit) >= k(c.cos_on_target));
  Select(on, k(1.0f), k(0.0f)).Store(b.on_target + o);
}

template <class L>
void Block(GazePoseBlock& b, GazeEyeBlock& e, const GazePoseConstants& c) {
  for (int o = 0; o < kGazeBlock; o += L::kWidth) Lanes<L>(b, e, c, o);
}

}  // namespace gaze_pass
}  // namespace enliven::runtime
