// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What GripJob derives from its parameters and how it lays out its noise, shared with the
// runtime's pass that computes the same grip across characters (8 at a time) and must give
// the job's bits: one definition of the streams, the lanes and the clamps for both.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "enliven/animation/grip.h"

namespace enliven::animation::grip_layout {

// 1D gradient noise along time (noise.h). It makes ~0.75 mean-crossing cycles per
// lattice cell (see idle_noise_layout.h), so a channel of f Hz moves f / 0.75 cells a second.
inline constexpr double kCellsPerCycle = 1.0 / 0.75;

// Noise streams of a character's key.
inline constexpr uint64_t kFingerStream = 0;
inline constexpr uint64_t kWanderStream = 1;
inline constexpr uint64_t kCycleStream = 2;  // + hand

/// Hash groups, each with its own cache in GripState::hashes: the finger wander, the hand
/// wander, and each hand's cycle (2 + hand).
inline constexpr int kFingerGroup = 0;
inline constexpr int kWanderGroup = 1;
inline constexpr int kCycleGroup = 2;
inline constexpr int kGroupCount = 4;

// Finger noise lanes: [hand * 5 + finger], padded to whole 4-channel vectors.
inline constexpr int kFingerLanes = 2 * kGripFingerCount + 2;
static_assert(kFingerLanes == sizeof(GripState::finger_phase) / sizeof(float));
// Grip lanes of one hand: the five fingers, the hand's own effective tension (no bias,
// no finger wander), and padding to two whole vectors.
inline constexpr int kGripLanes = 8;
inline constexpr int kEffectiveLane = kGripFingerCount;

/// x if finite, clamped to [lo, hi], else `fallback`.
inline float ClampFinite(float x, float lo, float hi, float fallback) {
  return std::isfinite(x) ? std::clamp(x, lo, hi) : fallback;
}

/// What the job derives from its parameters, the same for every character of a run.
struct Shape {
  float response_s = 0.0f;
  // Each fidget amplitude is capped at 0.3, so together they stay below 1: the free
  // tension then rises strictly with the drive (slope >= 1 - 0.9 (1 - rest) > 0), which is
  // what keeps the curl monotonic in tension whatever the noise does.
  float cycle_amp = 0.0f, noise_amp = 0.0f, finger_amp = 0.0f;
  float rest = 0.0f, influence = 0.0f, margin = 0.0f;  ///< [0, 1]
  double wander_rate = 0.0, finger_rate = 0.0;        ///< Cells per second.
  /// Per grip lane: its bias and the weight of its finger's own wander.
  float lane_bias[kGripLanes] = {};
  float lane_finger_amp[kGripLanes] = {};
  /// Curl = base + span * grip, per finger and joint.
  float base[kGripFingerCount][kGripJointCount] = {};
  float span[kGripFingerCount][kGripJointCount] = {};
};

inline Shape MakeShape(const GripParams& p) {
  auto clamp01 = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
  Shape c;
  c.response_s = p.response_s;
  c.cycle_amp = std::clamp(p.cycle_amplitude, 0.0f, 0.3f);
  c.noise_amp = std::clamp(p.noise_amplitude, 0.0f, 0.3f);
  c.finger_amp = std::clamp(p.finger_noise_amplitude, 0.0f, 0.3f);
  c.rest = clamp01(p.rest_motion_share);
  c.influence = clamp01(p.hold_influence);
  c.margin = clamp01(p.hold_open_margin);
  c.wander_rate = double{p.noise_hz} * kCellsPerCycle;
  c.finger_rate = double{p.finger_noise_hz} * kCellsPerCycle;
  for (int f = 0; f < kGripFingerCount; ++f) {
    c.lane_bias[f] = p.finger_bias[f];
    c.lane_finger_amp[f] = c.finger_amp;
  }
  for (int f = 0; f < kGripFingerCount; ++f) {
    const float* lo = f == 0 ? p.thumb_base_rad : p.finger_base_rad;
    const float* hi = f == 0 ? p.thumb_max_rad : p.finger_max_rad;
    for (int j = 0; j < kGripJointCount; ++j) {
      c.base[f][j] = lo[j];
      c.span[f][j] = hi[j] - lo[j];
    }
  }
  return c;
}

/// The smoothing of one step of `step` seconds (at most kGripMaxStep): the share of the
/// way the smoothed drives move towards the game's.
inline float Alpha(const Shape& c, float step) {
  return c.response_s > 0.0f ? 1.0f - std::exp(-step / c.response_s) : 1.0f;
}

}  // namespace enliven::animation::grip_layout
