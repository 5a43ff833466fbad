// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Idle noise: the small, never-still drift of a living body at rest (head, neck, chest,
// shoulders, a trace of brow and mouth), as layered smooth noise in the manner of Perlin's
// Improv (Perlin & Goldberg 1996). One IdleNoiseState per character, in a flat array the
// caller owns; IdleNoiseJob advances any contiguous range of them. A separate controller
// so that gaze (or anything else) can reuse or couple to it without reading its state.
//
// Amplitudes are judgement, not data: HUMAN_DATA 8 found no published idle amplitudes.
// Frequencies follow the slow head-motion band of Hale 2020 (J Nonverbal Behav 44:63,
// 0.2-1.1 Hz), well below its fast listener nods (2.6-6.5 Hz).

#include <cstdint>
#include <span>

#include "enliven/animation/noise.h"

namespace enliven::animation {

inline constexpr uint32_t kIdleNoiseMaxOctaves = 4;

/// Channel amplitudes and spectrum. Angles are peak offsets, radians; Euler order of each
/// triple is X pitch, Y yaw, Z roll.
struct IdleNoiseParams {
  float head_rad[3] = {0.02618f, 0.02618f, 0.01222f};      ///< 1.5 / 1.5 / 0.7 deg.
  float neck_rad[3] = {0.01396f, 0.01396f, 0.00698f};      ///< 0.8 / 0.8 / 0.4 deg.
  float chest_rad[3] = {0.00698f, 0.00698f, 0.00698f};     ///< 0.4 deg.
  float shoulder_rad[3] = {0.00873f, 0.00873f, 0.00873f};  ///< 0.5 deg, each shoulder.
  float brow_inner_up = 0.05f;                             ///< Peak browInnerUp weight.
  float brow_down = 0.05f;                                 ///< Peak browDown weight, each side.
  float mouth_smile = 0.04f;                               ///< Peak mouthSmile weight, each side.
  /// Share of each side's own noise in the left/right face weights: 0 moves both sides
  /// together, 1 moves them independently. Faces are nearly but not quite symmetric.
  float face_asymmetry = 0.3f;  ///< [Limit: 0..1]
  /// Mean frequency of the first octave, Hz. Inside Hale 2020's 0.2-1.1 Hz band.
  float base_frequency_hz = 0.3f;
  /// Octaves summed on the head (and on the brow signal both sides share); the neck,
  /// trunk and the rest of the face, a fraction of a degree or a few percent of a weight,
  /// read the first octave only, scaled to the same RMS. [Limit: 1..kIdleNoiseMaxOctaves]
  uint32_t octaves = 2;
  float octave_gain = 0.5f;  ///< Amplitude ratio of each octave to the one below
                             ///< (frequency doubles), so the slow drift dominates.
  /// Frequency ratio of the chest and shoulders to the head: the trunk is heavier and
  /// drifts more slowly. (Tune this and `octaves` offline: unlike the drives and
  /// `base_frequency_hz`, changing them while running moves the trunk, or the head, to a
  /// new place.)
  float body_frequency_ratio = 0.7f;
};

/// Per-frame inputs that the mood layer (or the game) sets per character.
struct IdleNoiseDrives {
  float amplitude = 1.0f;        ///< Multiplies every channel. [Limit: 0..5]
  float frequency_scale = 1.0f;  ///< Multiplies every frequency; never makes the motion
                                 ///< jump. [Limit: 0.1..5]
  /// Multiplies the face channels (brows, mouth corners) on top of `amplitude`, so that
  /// the mood can make the face livelier without moving the head more. [Limit: 0..5]
  float face_amplitude = 1.0f;
};

/// Noise channels: 3 each for head, neck, chest and both shoulders, 6 for the face.
inline constexpr int kIdleNoiseChannelCount = 21;

/// Persistent per-character idle-noise state. Plain data: copy it to snapshot a character.
struct IdleNoiseState {
  /// Noise time, in lattice cells of the first octave: the frequency scales its rate, not
  /// its value, so a frequency change cannot jump. A double: exact after days of play.
  double s = 0.0;
  /// Seed of this character's noise lattice (see noise.h): its own gradients everywhere.
  uint64_t key = 0;
  /// Where each channel sits inside a lattice cell, [0, 1) cells, so that the channels
  /// (whose noise is 0 at lattice points) never pass through zero together. Padded to
  /// whole 4-channel vectors: the last 3 are unused.
  float phase[kIdleNoiseChannelCount + 3] = {};
  /// The lattice hashes of the head group, the body group and each finer octave.
  NoiseHashCache hashes[2 + kIdleNoiseMaxOctaves - 1];
};

/// One character's idle offsets for this frame. Rotations are small Euler offsets
/// (X pitch, Y yaw, Z roll) in parent space, to add on top of the pose; 0 when still.
struct IdleNoiseOutput {
  float head_rad[3] = {0.0f, 0.0f, 0.0f};
  float neck_rad[3] = {0.0f, 0.0f, 0.0f};
  float chest_rad[3] = {0.0f, 0.0f, 0.0f};
  float left_shoulder_rad[3] = {0.0f, 0.0f, 0.0f};
  float right_shoulder_rad[3] = {0.0f, 0.0f, 0.0f};
  float brow_inner_up = 0.0f;  ///< Face weights, non-negative, in [0, 1].
  float brow_down_left = 0.0f;
  float brow_down_right = 0.0f;
  float mouth_smile_left = 0.0f;
  float mouth_smile_right = 0.0f;
};

/// Initial state for a character: its own noise lattice and phases, so that no two
/// characters drift alike. (`params` is unused today; it keeps the signature of the other
/// controllers and room for per-character draws.)
IdleNoiseState MakeIdleNoiseState(uint64_t seed, const IdleNoiseParams& params);

/// The longest step integrated at once.
inline constexpr float kIdleNoiseMaxStep = 0.1f;

/// Advances `states` by `dt` and writes one IdleNoiseOutput per state.
struct IdleNoiseJob {
  float dt = 0.0f;                          ///< Seconds. [Limit: >= 0, finite]
  const IdleNoiseParams* params = nullptr;  ///< Shared by the range.
  std::span<const IdleNoiseDrives> drives;  ///< One per state.
  std::span<IdleNoiseState> states;
  std::span<IdleNoiseOutput> outputs;  ///< One per state.

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates.
  bool Run() const;
};

}  // namespace enliven::animation
