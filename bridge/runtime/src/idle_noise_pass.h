// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The idle noise (animation::IdleNoiseJob) for a block of 8 characters at once. Each due
// character's lane first moves its noise time on and finds its cells' hashes, one lane at
// a time (AdvanceNoiseLane: a double, a cache check, rarely a hash); the pass then computes
// every channel of all 8 lanes with one instruction per operation (simd_lanes.h) into the
// block's output rows (IdleNoiseRows), which the body, gaze and face stages read.
// Written once over the lane type, every step is the job's float or integer operation in
// the job's order (noise.h's AddGradientNoiseLanes, idle_noise.cpp), so it gives the job's
// bits on every width.

#include <cstdint>

#include "enliven/animation/idle_noise.h"
#include "enliven/animation/idle_noise_layout.h"
#include "enliven/animation/noise.h"
#include "enliven/animation/simd_lanes.h"
#include "enliven/runtime/noise_columns.h"
#include "noise_lanes.h"

namespace enliven::runtime {

/// What one frame asks of a block's lanes: which run the noise this frame, and how far
/// the others move towards where the last run headed (their share of the span left).
struct NoiseFrame {
  uint8_t due[kNoiseBlock] = {};
  float share[kNoiseBlock] = {};
};

/// Lane `lane` of `b` one step of `dt` seconds on (clamped as the job clamps it), with its
/// drives `d`: its noise time, hash caches and the pass's inputs.
void AdvanceNoiseLane(IdleNoiseBlock& b, int lane, const animation::idle_noise_layout::Shape& c,
                      const animation::IdleNoiseDrives& d, float dt);

/// One frame of all 8 lanes of `b` and its `rows`, with the widest lanes this CPU has (as
/// RunGazePosePass chooses them): each due lane (advanced first) starts from where its last
/// run headed and runs the noise one span ahead; each other lane moves its share of the
/// way there. Only for a block whose lanes are all the caller's (it stores whole columns);
/// the others go through RunNoiseLanes. `any_due`: some lane is due (else only the blend).
void RunNoiseBlock(const IdleNoiseBlock& b, IdleNoiseRows& rows,
                   const animation::idle_noise_layout::Shape& c, const NoiseFrame& f,
                   bool any_due);
/// The same for lanes [lo, hi) alone, reading and writing nothing of the others (another
/// thread may be updating them).
void RunNoiseLanes(IdleNoiseBlock& b, IdleNoiseRows& rows, int lo, int hi,
                   const animation::idle_noise_layout::Shape& c, const NoiseFrame& f);
/// RunNoiseBlock on lanes of one width (1, 4 or 8), for the tests that compare them.
/// False, and nothing done, when this build or CPU lacks that width.
bool RunNoiseBlockOn(int width, const IdleNoiseBlock& b, IdleNoiseRows& rows,
                     const animation::idle_noise_layout::Shape& c, const NoiseFrame& f,
                     bool any_due);

namespace noise_pass {

using namespace animation::idle_noise_layout;  // NOLINT: the pass is written in its names
using noise_lanes::AddGroup;

/// Lanes [o, o + L::kWidth) of the block: IdleNoiseJob::Run's loop body after the noise
/// time and the hashes, into `v` (IdleNoiseOutput's rows).
template <class L>
void Values(const IdleNoiseBlock& b, const Shape& c, int o, L (&out)[kNoiseRows]) {
  const auto k = [](float x) { return L::Set(x); };
  L phase[kLanes], sum[kLanes];
  for (int ch = 0; ch < kLanes; ++ch) {
    phase[ch] = L::Load(b.phase[ch] + o);
    sum[ch] = k(0.0f);
  }
  // First octave of every channel, then the finer octaves of the detail channels.
  auto group = [&](int g, const L* p, int count, L weight, L* into) {
    AddGroup<L>(b.t0[g], b.hash[g], o, p, count, weight, into);
  };
  group(kHeadGroup, phase, kHeadSpeedChannels, k(1.0f), sum);
  group(kBodyGroup, phase + kChest, kBodyLanes, k(1.0f), sum + kChest);
  L detail[kDetailChannels];
  for (int ch = 0; ch < kDetailChannels; ++ch) detail[ch] = phase[kChest + ch];
  for (uint32_t oct = 1; oct < c.octaves; ++oct) {
    if (oct > 1) {
      for (L& p : detail) {
        const L u = p + k(kOctavePhaseShift);  // >= 0, so truncation is floor
        p = u - L::FromInt(Truncate(u));
      }
    }
    group(static_cast<int>(1 + oct), detail, kDetailChannels, k(c.weights[oct]), sum);
  }
  const L amp = L::Load(b.amplitude + o);
  L v[kLanes];
  for (int ch = 0; ch < kLanes; ++ch) {
    const L x = sum[ch] * k(c.norm[ch]);
    const L x2 = x * x;
    v[ch] = amp * k(c.peak[ch]) *
            (x * (k(kShapeSlope) + x2 * (k(kShapeCubic) + x2 * k(kShapeQuintic))));
  }
  for (int axis = 0; axis < 3; ++axis) {
    out[kNoiseHead + axis] = v[kHead + axis];
    out[kNoiseNeck + axis] = v[kNeck + axis];
    out[kNoiseChest + axis] = v[kChest + axis];
    out[kNoiseLeftShoulder + axis] = v[kLeftShoulder + axis];
    out[kNoiseRightShoulder + axis] = v[kRightShoulder + axis];
  }
  // One brow and one mouth signal shared by both sides, each side mixing in its own.
  const L asym = k(c.asym);
  const L brow = v[kBrow];
  const L brow_l = brow + (v[kBrowLeft] - brow) * asym;
  const L brow_r = brow + (v[kBrowRight] - brow) * asym;
  const L mouth = v[kMouth];
  const L mouth_l = mouth + (v[kMouthLeft] - mouth) * asym;
  const L mouth_r = mouth + (v[kMouthRight] - mouth) * asym;
  const L face_amp = L::Load(b.face_amplitude + o);
  // std::min(face_amp * peak * max(x, 0), 1).
  auto weight = [&](float peak, L x) {
    const L w = face_amp * k(peak) * (k(0.5f) * (x + Abs(x)));
    return Select(k(1.0f) < w, k(1.0f), w);
  };
  out[kNoiseBrowInnerUp] = weight(c.brow_up_peak, brow);
  out[kNoiseBrowDownLeft] = weight(c.brow_down_peak, -brow_l);
  out[kNoiseBrowDownRight] = weight(c.brow_down_peak, -brow_r);
  out[kNoiseSmileLeft] = weight(c.smile_peak, mouth_l);
  out[kNoiseSmileRight] = weight(c.smile_peak, mouth_r);
}

/// RunNoiseBlock on lanes [o, o + L::kWidth). Per row, as the pool did per character: a
/// due lane's `now` becomes its `to` (where the last run headed) and its `to` the new run;
/// another lane's `now` moves on by its share, now + (to - now) * share.
template <class L>
void FrameLanes(const IdleNoiseBlock& b, IdleNoiseRows& rows, const Shape& c, const NoiseFrame& f,
                bool any_due, int o) {
  using M = typename L::Mask;
  const M due = L::MaskFrom(f.due + o);
  const L share = L::Load(f.share + o);
  L v[kNoiseRows];
  if (any_due) Values<L>(b, c, o, v);
  for (int r = 0; r < kNoiseRows; ++r) {
    const L to = L::Load(rows.to[r] + o);
    const L now = L::Load(rows.now[r] + o);
    if (any_due) {
      Select(due, v[r], to).Store(rows.to[r] + o);
      Select(due, to, now + (to - now) * share).Store(rows.now[r] + o);
    } else {
      (now + (to - now) * share).Store(rows.now[r] + o);
    }
  }
}

template <class L>
void FrameBlock(const IdleNoiseBlock& b, IdleNoiseRows& rows, const Shape& c, const NoiseFrame& f,
                bool any_due) {
  for (int o = 0; o < kNoiseBlock; o += L::kWidth) FrameLanes<L>(b, rows, c, f, any_due, o);
}

}  // namespace noise_pass
}  // namespace enliven::runtime
