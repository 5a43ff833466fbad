// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The grip (animation::GripJob) for a block of 8 characters at once, as the idle noise
// (idle_noise_pass.h): each due lane first follows its drives and finds its cells' hashes
// alone (AdvanceGripLane); the pass then computes the noise, the grip and each finger
// joint's half-curl sine and cosine for all 8 lanes with one instruction per operation
// (simd_lanes.h). Written once over the lane type, every step is the job's float or
// integer operation in the job's order (grip.cpp, noise.h, and fast_trig.h's
// SinCosHalfCurl, which the body stage ran per character), so it gives their bits on every
// width.

#include <cstdint>

#include "enliven/animation/fast_trig.h"
#include "enliven/animation/grip.h"
#include "enliven/animation/grip_layout.h"
#include "enliven/animation/simd_lanes.h"
#include "enliven/runtime/grip_columns.h"
#include "noise_lanes.h"

namespace enliven::runtime {

/// Lane `lane` of `b` one step of `dt` seconds on (clamped as the job clamps it), with its
/// drives `d`: its smoothed drives, time, hash caches and the pass's inputs.
void AdvanceGripLane(GripBlock& b, int lane, const animation::grip_layout::Shape& c,
                     const animation::GripDrives& d, float dt);

/// The pass on all 8 lanes of `b`, keeping the results of the lanes whose `due` byte is
/// set (advanced first), with the widest lanes this CPU has. Only for a block whose lanes
/// are all the caller's (it stores whole columns); the others go through RunGripLanes.
void RunGripBlock(GripBlock& b, const animation::grip_layout::Shape& c, const uint8_t* due);
/// The same for lanes [lo, hi) of `b` alone, reading and writing nothing of the others.
void RunGripLanes(GripBlock& b, int lo, int hi, const animation::grip_layout::Shape& c,
                  const uint8_t* due);
/// RunGripBlock on lanes of one width (1, 4 or 8), for the tests that compare them.
/// False, and nothing done, when this build or CPU lacks that width.
bool RunGripBlockOn(int width, GripBlock& b, const animation::grip_layout::Shape& c,
                    const uint8_t* due);

namespace grip_pass {

using namespace animation::grip_layout;  // NOLINT: the pass is written in its names
using animation::kGripFingerCount;
using animation::kGripHandCount;
using animation::kGripJointCount;

// grip.cpp's branch-free max(x, 0), min(x, 1) and clamp to [0, 1].
template <class L>
L PositivePart(L x) {
  return L::Set(0.5f) * (x + Abs(x));
}
template <class L>
L AtMostOne(L x) {
  return L::Set(1.0f) - PositivePart(L::Set(1.0f) - x);
}
template <class L>
L Clamp01(L x) {
  return AtMostOne(PositivePart(x));
}

/// Lanes [o, o + L::kWidth): GripJob::Run's loop body after the smoothing and the hashes.
template <class L>
void Lanes(GripBlock& b, const Shape& c, const uint8_t* due_lanes, int o) {
  using noise_lanes::AddGroup;
  const auto k = [](float v) { return L::Set(v); };
  const typename L::Mask due = L::MaskFrom(due_lanes + o);
  // The noise: each finger's own wander (both hands), each hand's wander and cycle.
  L phase[kFingerLanes], own[kFingerLanes];
  for (int ch = 0; ch < kFingerLanes; ++ch) {
    phase[ch] = L::Load(b.finger_phase[ch] + o);
    own[ch] = k(0.0f);
  }
  AddGroup<L>(b.t0[kFingerGroup], b.hash[kFingerGroup], o, phase, kFingerLanes, k(1.0f), own);
  L wander_phase[kGripHandCount], wander[kGripHandCount];
  for (int h = 0; h < kGripHandCount; ++h) {
    wander_phase[h] = L::Load(b.wander_phase[h] + o);
    wander[h] = k(0.0f);
  }
  AddGroup<L>(b.t0[kWanderGroup], b.hash[kWanderGroup], o, wander_phase, kGripHandCount,
              k(1.0f), wander);
  for (int h = 0; h < kGripHandCount; ++h) {
    const L t = L::Load(b.tension[h] + o);
    const L hold_w = L::Load(b.hold[h] + o);
    const L free_w = k(1.0f) - hold_w;
    const L held_at = L::Load(b.hold_tension[h] + o);
    const L fidget_gain = k(c.rest) + k(1.0f - c.rest) * t;
    const L cycle =
        noise_lanes::Single<L>(b.t0[kCycleGroup + h], b.hash[kCycleGroup + h], o);
    const L hand_fidget = k(c.cycle_amp) * cycle + k(c.noise_amp) * wander[h];
    // The job's hold branch per lane: not holding gives the free grip (the same bits as
    // the weighted sum at hold 0, grip.cpp).
    const typename L::Mask holding = k(0.0f) < hold_w;
    L grip[kEffectiveLane + 1];
    for (int lane = 0; lane <= kEffectiveLane; ++lane) {
      const L bias = k(c.lane_bias[lane]);
      // (The effective lane reads the next finger's wander times 0, as the job does.)
      const L u = t + bias + fidget_gain * (hand_fidget + k(c.lane_finger_amp[lane]) *
                                                              own[h * kGripFingerCount + lane]);
      const L pose = held_at + bias;
      const L open_limit = AtMostOne(pose - k(c.margin));
      const L squeezed = pose + k(c.influence) * (u - pose);
      const L held = PositivePart(AtMostOne(open_limit + PositivePart(squeezed - open_limit)));
      grip[lane] = Select(holding, Clamp01(u) * free_w + held * hold_w, Clamp01(u));
    }
    auto keep = [&](float* column, L v) {
      Select(due, v, L::Load(column + o)).Store(column + o);
    };
    keep(b.effective_tension[h], grip[kEffectiveLane]);
    for (int f = 0; f < kGripFingerCount; ++f) {
      for (int j = 0; j < kGripJointCount; ++j) {
        const int curl = (h * kGripFingerCount + f) * kGripJointCount + j;
        const L rad = k(c.base[f][j]) + k(c.span[f][j]) * grip[f];
        L s, cs;
        animation::SinCosHalfCurl(k(0.5f) * rad, &s, &cs);
        keep(b.sin_half[curl], s);
        keep(b.cos_half[curl], cs);
      }
    }
  }
}

template <class L>
void Block(GripBlock& b, const Shape& c, const uint8_t* due) {
  for (int o = 0; o < kGripBlock; o += L::kWidth) Lanes<L>(b, c, due, o);
}

}  // namespace grip_pass
}  // namespace enliven::runtime
