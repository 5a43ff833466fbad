// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Procedural hand grip: finger flexion from a tension drive (0 relaxed .. 1 fist), with the
// slow clench-and-release of someone waiting, and a hold mode that keeps the fingers on an
// object. One GripState per character (both hands), in a flat array the caller owns;
// GripJob advances any contiguous range of them.
//
// No tremor on purpose: physiological tremor (6-12 Hz) has a modal amplitude of 0.01 g
// against a visibility threshold of 0.007 g (HUMAN_DATA 7), so a resting hand should look
// still. All motion here is slower than 1 Hz.

#include <cstdint>
#include <span>

#include "enliven/animation/noise.h"

namespace enliven::animation {

inline constexpr int kGripHandCount = 2;    ///< 0 left, 1 right.
inline constexpr int kGripFingerCount = 5;  ///< Thumb, index, middle, ring, little.
inline constexpr int kGripJointCount = 3;   ///< Base to tip (see GripOutput::curl_rad).

/// Shape of the grip. Angles are flexion about each joint's own bend axis, radians.
struct GripParams {
  /// Finger flexion at tension 1 (a fist), MCP / PIP / DIP: 80 / 95 / 65 deg, inside the
  /// normal active ranges (MCP > 90, PIP > 100, DIP > 80 deg; clinical norms, GPnotebook)
  /// so that a fist never looks dislocated.
  float finger_max_rad[3] = {1.3963f, 1.6581f, 1.1345f};
  /// Finger flexion at tension 0, MCP / PIP / DIP: 12 / 15 / 10 deg. A relaxed hand is
  /// slightly curled, well below the 61 / 60 / 39 deg of functional grasps (Hume 1990, J
  /// Hand Surg Am 15:240).
  float finger_base_rad[3] = {0.2094f, 0.2618f, 0.1745f};
  /// Thumb flexion at tension 1, CMC / MCP / IP: 20 / 45 / 60 deg. The thumb curls less
  /// than the fingers (active MCP > 55, IP > 80 deg; functional 21 / 18 deg, Hume 1990).
  float thumb_max_rad[3] = {0.3491f, 0.7854f, 1.0472f};
  /// Thumb flexion at tension 0, CMC / MCP / IP: 5 / 8 / 10 deg.
  float thumb_base_rad[3] = {0.0873f, 0.1396f, 0.1745f};
  /// Tension offset per finger (thumb, index, middle, ring, little): flexion rises from the
  /// radial to the ulnar side (MCP flexion in daily tasks: index 60, middle 75, ring 80,
  /// little 85 deg; Hayashi & Shimizu 2013, J Hand Ther 26:69), so fingers never curl in
  /// lockstep.
  float finger_bias[5] = {0.0f, -0.04f, 0.0f, 0.03f, 0.06f};
  /// The slow clench-and-release cycle: a smooth noise whose mean frequency is drawn per
  /// hand in [min, max] Hz, with this peak amplitude in tension units.
  float cycle_hz_min = 0.05f;
  float cycle_hz_max = 0.2f;
  float cycle_amplitude = 0.08f;  ///< [Limit: 0..0.3]
  /// Faster, smaller wander on top of the cycle (still far below tremor frequencies).
  float noise_hz = 0.4f;
  float noise_amplitude = 0.06f;  ///< Tension units. [Limit: 0..0.3]
  /// Each finger's own wander, so that they do not move as one block.
  float finger_noise_hz = 0.3f;
  float finger_noise_amplitude = 0.03f;  ///< Tension units. [Limit: 0..0.3]
  /// Share of the fidget amplitude left at tension 0: a relaxed hand almost rests, a tense
  /// one clenches and releases. [Limit: 0..1]
  float rest_motion_share = 0.35f;
  /// While holding, the free tension (drive plus fidget) moves the grip around the hold
  /// pose by this fraction only: a tense character squeezes, a calm one eases off.
  float hold_influence = 0.15f;  ///< [Limit: 0..1]
  /// While holding, the grip opens at most this far (tension units) below the hold pose.
  float hold_open_margin = 0.03f;  ///< [Limit: 0..1]
  /// Time constant with which tension, hold and hold tension are followed: a fist closes
  /// in a few tenths of a second, and a toggled hold blends instead of popping.
  float response_s = 0.12f;
};

/// Per-frame inputs, per hand (index 0 left, 1 right).
struct GripDrives {
  float tension[2] = {0.2f, 0.2f};       ///< 0 relaxed .. 1 fist. [Limit: 0..1]
  float hold[2] = {0.0f, 0.0f};          ///< 1 while the hand holds an object. [Limit: 0..1]
  float hold_tension[2] = {0.5f, 0.5f};  ///< The held object's grip pose. [Limit: 0..1]
};

/// Persistent per-character grip state. Plain data: copy it to snapshot a character.
/// All randomness is drawn at creation (noise lattice key, phases, cycle frequencies):
/// the motion then depends only on time, so it is the same at any frame rate.
struct GripState {
  double t = 0.0;                    ///< Seconds of noise time.
  uint64_t key = 0;                  ///< Seed of this character's noise lattice (noise.h).
  float cycle_hz[2] = {0.1f, 0.1f};  ///< Per-hand mean cycle frequency.
  /// Where each noise channel sits inside a lattice cell, [0, 1) cells, so that they
  /// never pass through zero together: the cycle and the wander per hand, and each
  /// finger's own wander, [hand * 5 + finger]. The last two are padding (unused).
  float cycle_phase[2] = {};
  float wander_phase[2] = {};
  float finger_phase[2 * kGripFingerCount + 2] = {};
  float tension[2] = {0.0f, 0.0f};  ///< Smoothed drives.
  float hold[2] = {0.0f, 0.0f};
  float hold_tension[2] = {0.0f, 0.0f};
  uint32_t primed = 0;  ///< 0 until the first Run snaps to the drives.
  /// The lattice hashes of the finger wander, the hand wander and each hand's cycle.
  NoiseHashCache hashes[4];
};

/// One character's finger pose for this frame.
struct GripOutput {
  /// Flexion per hand (0 left, 1 right), finger (thumb, index, middle, ring, little) and
  /// joint level, base to tip: proximal / intermediate / distal for fingers (MCP, PIP,
  /// DIP), metacarpal / proximal / distal for the thumb (CMC, MCP, IP), as VRM names
  /// the bones. Radians, positive = curl towards the palm, about the joint's bend axis.
  float curl_rad[2][5][3] = {};
  /// Per-hand tension after fidget and hold, before the per-finger variation. [0, 1]
  float effective_tension[2] = {0.0f, 0.0f};
};

/// Initial state for a character: its own noise lattice, phases and per-hand cycle
/// frequencies.
GripState MakeGripState(uint64_t seed, const GripParams& params);

/// The longest step integrated at once (a hitch does not complete a fist in one frame).
inline constexpr float kGripMaxStep = 0.1f;

/// Advances `states` by `dt` and writes one GripOutput per state.
struct GripJob {
  float dt = 0.0f;                     ///< Seconds. [Limit: >= 0, finite]
  const GripParams* params = nullptr;  ///< Shared by the range.
  std::span<const GripDrives> drives;  ///< One per state.
  std::span<GripState> states;
  std::span<GripOutput> outputs;  ///< One per state.

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates.
  bool Run() const;
};

}  // namespace enliven::animation
