// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// How IdleNoiseJob lays out its channels and what it derives from its parameters, shared
// with the runtime's pass that computes the same noise across characters (8 at a time)
// and must give the job's bits: one definition of the layout, the streams and the shaping
// for both.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "enliven/animation/idle_noise.h"
#include "enliven/animation/noise.h"

namespace enliven::animation::idle_noise_layout {

// Channels in the order of IdleNoiseState::phase: first those that move at the head's
// speed (head, neck, face), then the slower trunk (chest, shoulders). The first 4 (the
// head, and the brow signal both sides share) sum all octaves; the others, a fraction of
// a degree or a few percent of a weight, read the first octave only: their detail would
// not show, and would cost as much again.
inline constexpr int kHead = 0;
inline constexpr int kBrow = 3;
inline constexpr int kNeck = 4;
inline constexpr int kMouth = 7;
inline constexpr int kBrowLeft = 8;
inline constexpr int kBrowRight = 9;
inline constexpr int kMouthLeft = 10;
inline constexpr int kMouthRight = 11;
inline constexpr int kChest = 12;
inline constexpr int kLeftShoulder = 15;
inline constexpr int kRightShoulder = 18;
inline constexpr int kHeadSpeedChannels = kChest;
inline constexpr int kDetailChannels = 4;  // one vector
// The trunk's 9 channels padded to whole 4-channel vectors (the last lanes are computed
// and unused): cheaper than a scalar tail, and the phases are padded to match.
inline constexpr int kBodyLanes = 12;
inline constexpr int kLanes = kChest + kBodyLanes;
static_assert(kRightShoulder + 3 == kIdleNoiseChannelCount);
static_assert(kLanes == sizeof(IdleNoiseState::phase) / sizeof(float));
static_assert(kHeadSpeedChannels <= kNoiseChannelsPerHash);
static_assert(kBodyLanes <= kNoiseChannelsPerHash);

/// Hash groups, each with its own cache in IdleNoiseState::hashes: the head's speed, the
/// trunk's, then each finer octave of the detail channels (octave o in group 1 + o).
inline constexpr int kHeadGroup = 0;
inline constexpr int kBodyGroup = 1;
inline constexpr int kGroupCount = 2 + kIdleNoiseMaxOctaves - 1;
static_assert(kGroupCount == sizeof(IdleNoiseState::hashes) / sizeof(NoiseHashCache));

// Noise streams of a character's key: one per speed group and octave.
inline constexpr uint64_t kHeadStream = 0;  // + octave
inline constexpr uint64_t kBodyStream = kIdleNoiseMaxOctaves;

// 1D gradient noise along time (noise.h), one curve per channel. It is 0 at every lattice
// point and turns once or twice in between: one octave read at 1 cell/s crosses its mean
// 0.75 times a second on long seeded runs, so 0.75 cycles per cell makes
// base_frequency_hz the first octave's measured mean frequency.
inline constexpr double kCellsPerCycle = 1.0 / 0.75;
// The finer octaves take the trunk's phases (as random, and in other streams); each
// octave past the second moves them on by 1 / golden ratio, so none lines up with another.
inline constexpr float kOctavePhaseShift = 0.618034f;

// The odd quintic a x + (2.5 - 2a) x^3 + (a - 1.5) x^5: 1 with zero slope at 1, rising
// all the way there (for a <= 1.875), slope a at 0, and below 1 just past 1 too. The
// normalised octave sum is within [-1, 1] by construction (to rounding) and rarely comes
// near +-1, so this lifts the typical motion towards the set amplitude while keeping the
// amplitude a bound, with no flat top. a = 1.71 is the slope 1.5 of the cubic soft clip
// this controller used with GLM's 2D field, times 1.14: the 1D noise has ~12% less RMS,
// and this restores the old typical amplitude (measured on long seeded runs). Plain
// arithmetic, where a clamp would make GCC branch instead of vectorising.
inline constexpr float kShapeSlope = 1.71f;
inline constexpr float kShapeCubic = 2.5f - 2.0f * kShapeSlope;
inline constexpr float kShapeQuintic = kShapeSlope - 1.5f;

/// What the job derives from its parameters, the same for every character of a run.
struct Shape {
  uint32_t octaves = 1;  ///< Clamped to [1, kIdleNoiseMaxOctaves].
  float weights[kIdleNoiseMaxOctaves] = {};  ///< Octave o's weight, gain^o.
  float norm[kLanes] = {};  ///< Scales each lane's octave sum into [-1, 1].
  float peak[kLanes] = {};  ///< Each lane's peak (1 for the face's, applied after the mix).
  double body_ratio = 1.0;  ///< The trunk's frequency over the head's.
  double base_hz = 0.0;
  float asym = 0.0f;  ///< Face asymmetry, [0, 1].
  float brow_up_peak = 0.0f, brow_down_peak = 0.0f, smile_peak = 0.0f;  ///< >= 0
};

/// The shape of `params`, clamped as the job reads them.
Shape MakeShape(const IdleNoiseParams& params);

/// One character's drives as the job reads them: a non-finite one is its default.
struct Drives {
  float amplitude;        ///< [0, 5]
  double frequency;       ///< [0.1, 5]
  float face_amplitude;   ///< [0, 5]
};
inline Drives ReadDrives(const IdleNoiseDrives& d) {
  auto clamp = [](float x, float lo, float hi, float fallback) {
    return std::isfinite(x) ? std::clamp(x, lo, hi) : fallback;
  };
  return {clamp(d.amplitude, 0.0f, 5.0f, 1.0f), clamp(d.frequency_scale, 0.1f, 5.0f, 1.0f),
          clamp(d.face_amplitude, 0.0f, 5.0f, 1.0f)};
}

}  // namespace enliven::animation::idle_noise_layout
