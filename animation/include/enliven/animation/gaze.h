// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Eye-head coordination: splits a desired gaze direction between the eyes, the head and
// the neck. One GazeState per character, in a flat array the caller owns; GazeJob
// advances any contiguous range of them. No allocation, no logging, no exceptions.
//
// Angles are radians, yaw > 0 towards the character's left, pitch > 0 up (look_at.h).
// The desired gaze is given in the head-chain's parent space (the space of
// SolveLookAtYawPitch, e.g. the chest): a LookAtSolution's unclamped angles while a
// target exists, or the saccade wander (SaccadeOutput yaw_rad/pitch_rad) when not.
//
// Model (shared/HUMAN_DATA.md section 3):
// - The "head chain" is neck + head together. Its turn c is shared: neck = neck_share * c,
//   head (relative to the neck) = (1 - neck_share) * c. Gaze = c + eye (per axis).
// - The eyes follow the desired gaze minus the chain, clamped to their comfortable range,
//   at up to eye_max_speed (saccade-like). Because they always aim at desired - chain they
//   counter-rotate while the head turns (VOR gain 1): the gaze stays on target.
// - The head engages only when the eyes would have to sit more than eyes_only_amplitude
//   off-centre (Freedman & Sparks 1997: shifts < 20 deg with the eyes centred use no head).
//   It then starts after a latency that falls with the shift amplitude (139 ms at 10 deg,
//   50 ms at 40 deg, interpolated and clamped) and turns so that the eyes end at most
//   eye_settle_offset off-centre. While engaged its goal follows the target with that
//   dead band; once it has settled it disengages, and small corrections are eyes only.
// - Without a target (has_target 0) a disengaged head returns towards neutral, stopping
//   where the eyes are idle_eye_radius off-centre, so the wander stays mostly eyes only.
// - The chain moves with a speed limit and an acceleration limit (it brakes into its goal
//   without overshoot). Integration uses fixed sub-steps of at most kGazeSubstep, so the
//   motion hardly depends on the frame rate; per frame no joint moves further than its
//   speed limit times dt.

#include <cstdint>
#include <span>

#include "enliven/animation/look_at.h"

namespace enliven::animation {

inline constexpr float kGazeDegToRad = 0.017453292519943295f;

/// Shared by a range of characters. Angles radians, speeds rad/s.
struct GazeParams {
  /// Eye-in-head offset up to which a shift is made by the eyes alone (Freedman & Sparks
  /// 1997 [P]: < 20 deg with the eyes centred use no head). [Limit: 0..eye range]
  float eyes_only_amplitude = 20.0f * kGazeDegToRad;
  /// Comfortable eye range, eye-in-head (LaValle, HUMAN_DATA 3: yaw +-35, pitch +20/-25
  /// deg; Freedman & Sparks: the eye saturates at ~35 deg). The eyes never leave it.
  float eye_yaw_limit = 35.0f * kGazeDegToRad;         ///< +-this. [Limit: > 0]
  float eye_pitch_up_limit = 20.0f * kGazeDegToRad;    ///< [Limit: > 0]
  float eye_pitch_down_limit = 25.0f * kGazeDegToRad;  ///< Magnitude. [Limit: > 0]
  /// Eye speed cap (great-circle in yaw/pitch). Saccade peak velocity plateaus near
  /// 400-455 deg/s (HUMAN_DATA 2 [P]); 500 deg/s lets a 35 deg saccade end in 70 ms,
  /// inside the main sequence 25 + 2.4 ms/deg = 109 ms. [Limit: > 0]
  float eye_max_speed = 500.0f * kGazeDegToRad;
  /// Head latency after the eyes: latency_small_s at latency_small_amplitude, falling
  /// linearly to latency_large_s at latency_large_amplitude, clamped outside (human data,
  /// J-STAGE [P]: 139 ms at 10 deg, 50 ms at 40 deg). [Limit: >= 0 s]
  float latency_small_amplitude = 10.0f * kGazeDegToRad;
  float latency_small_s = 0.139f;
  float latency_large_amplitude = 40.0f * kGazeDegToRad;  ///< [Limit: > small amplitude]
  float latency_large_s = 0.050f;
  /// Head-chain speed caps (neck + head together; each joint gets its share, so neither
  /// exceeds these). 200 deg/s yaw is the product's choice; pitch slower (judgement: the
  /// head contributes less to vertical shifts, Freedman & Sparks). [Limit: > 0]
  float head_max_yaw_speed = 200.0f * kGazeDegToRad;
  float head_max_pitch_speed = 150.0f * kGazeDegToRad;
  /// Head-chain acceleration cap (judgement: full yaw speed within 0.1 s, so the head has
  /// covered little of a 50 deg shift when the eyes land, J-STAGE: 13 %). [Limit: > 0]
  float head_max_accel = 2000.0f * kGazeDegToRad;
  /// Once the head has settled, the eyes are at most this far off-centre per axis
  /// (judgement; below eyes_only_amplitude so corrections after it are eyes only).
  float eye_settle_offset = 10.0f * kGazeDegToRad;  ///< [Limit: 0..eyes_only_amplitude]
  /// Without a target the head returns towards neutral only until the eyes are this far
  /// off-centre (so wander saccades inside it stay eyes only). At most
  /// eyes_only_amplitude / sqrt(2) = 14.1 deg at the defaults, so that the return (per-axis
  /// speeds, not a straight path) never re-engages the head. [Limit: 0..eyes_only_amplitude]
  float idle_eye_radius = 14.0f * kGazeDegToRad;
  /// Neck's share of the head-chain turn; the head takes the rest. [Limit: 0..1]
  float neck_share = 0.4f;
  /// Range of the head-chain turn (the look-at's head limits: yaw +-60, pitch +35/-45 deg).
  LookAtLimits chain_limits;

  bool Validate() const;
};

/// Per-frame inputs per character. A non-finite angle holds the previous desired gaze.
struct GazeDrives {
  float desired_yaw = 0.0f;    ///< Desired gaze, head-chain parent space. (+ = left)
  float desired_pitch = 0.0f;  ///< (+ = up)
  /// 1: the gaze comes from a look-at target. 0: it is the saccade wander, and the head
  /// chain, when not engaged by a large shift, returns towards neutral (the eyes
  /// compensate) until the eyes are idle_eye_radius off-centre.
  uint8_t has_target = 0;
};

/// Persistent per-character state. Plain data. Default = everything centred and still.
struct GazeState {
  float eye_yaw = 0.0f;  ///< Eye-in-head.
  float eye_pitch = 0.0f;
  float chain_yaw = 0.0f;  ///< Neck + head turn, parent space.
  float chain_pitch = 0.0f;
  float chain_yaw_speed = 0.0f;  ///< rad/s, signed.
  float chain_pitch_speed = 0.0f;
  float goal_yaw = 0.0f;  ///< Head-chain goal while engaged.
  float goal_pitch = 0.0f;
  float latency_left_s = 0.0f;  ///< Time before the engaged head starts.
  float desired_yaw = 0.0f;     ///< Last finite desired gaze.
  float desired_pitch = 0.0f;
  uint8_t engaged = 0;  ///< The head is (about to be) moving to goal_*.
  /// The last Run ended on a sub-step that changed nothing, with these: the next Run
  /// skips its sub-steps while the desired gaze, the target flag and the key (the params
  /// and the sub-step length) stay as they were.
  uint8_t settled = 0;
  uint8_t settled_has_target = 0;
  uint32_t settled_key = 0;
};

/// One character's joints for this frame.
struct GazeOutput {
  float eye_yaw = 0.0f;  ///< Eyes relative to the head. Within the eye range.
  float eye_pitch = 0.0f;
  float head_yaw = 0.0f;  ///< Head relative to the neck.
  float head_pitch = 0.0f;
  float neck_yaw = 0.0f;  ///< Neck relative to the chain's parent.
  float neck_pitch = 0.0f;
  float gaze_yaw = 0.0f;  ///< neck + head + eye: the direction actually looked at.
  float gaze_pitch = 0.0f;
  uint8_t head_moving = 0;  ///< The head chain moved in this step.
};

/// The longest step integrated at once (a hitch does not teleport the head).
inline constexpr float kGazeMaxStep = 0.1f;
/// The longest integration sub-step.
inline constexpr float kGazeSubstep = 1.0f / 240.0f;

/// Head latency for a shift of `amplitude` rad (exposed for tests).
float GazeHeadLatency(const GazeParams& params, float amplitude);

/// Advances `states` by `dt` and writes one GazeOutput per state.
struct GazeJob {
  float dt = 0.0f;                     ///< Seconds. [Limit: >= 0, finite]
  const GazeParams* params = nullptr;  ///< Shared by the range; must Validate().
  std::span<const GazeDrives> drives;  ///< One per state.
  std::span<GazeState> states;
  std::span<GazeOutput> outputs;  ///< One per state.
  /// `outputs` hold what the last Run wrote for these states (the caller keeps them, as
  /// the states): a gaze at rest then leaves its output as it is instead of writing the
  /// same values again (a line left clean is not written back to memory).
  bool outputs_kept = false;

  bool Validate() const;
  /// Returns false (and does nothing) when Validate() fails. Never allocates or throws.
  bool Run() const;
};

}  // namespace enliven::animation
