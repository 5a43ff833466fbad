// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The look-at solve for many heads at once, for an engine (or a server) that aims its own
// crowd: each head's target in its parent's frame, yaw and pitch within the neck's limits,
// and the eye-head split of where the head settles, from columns of inputs into columns
// of outputs, 8 heads at a time on AVX2 (4 on SSE2). The same solve as
// animation::SolveLookAtYawPitch for the head's angles (to its atan2's 1e-5 rad, and the
// limits bit for bit when clamped), from a parent rotation given as a unit quaternion
// instead of a world matrix to decompose.
//
// The split is the gaze's settled state from rest (animation/gaze.h): a shift within
// eyes_only_amplitude is the eyes' alone; a larger one turns the head until the eyes sit
// eye_settle_offset off-centre on each axis, within the neck's limits, and the eyes take
// the rest within their range. (The moving gaze, with head latency and speed limits, is
// the runtime's gaze stage; this is where it comes to rest.)

#include <cstdint>

#include "enliven/animation/gaze.h"
#include "enliven/animation/look_at.h"

namespace enliven::runtime {

/// One batch's columns: element i of each column is head i. Inputs are read, outputs
/// written, for i < count; no column may be null except fallback_yaw.
struct LookAtBatch {
  uint32_t count = 0;
  /// Each head's parent (e.g. its neck) world rotation, unit quaternion w x y z (normalised
  /// here; a zero or non-finite one makes the head degenerate).
  const float* parent_rotation[4] = {};
  const float* head_position[3] = {};  ///< Look-at pivot, world space, metres.
  const float* target[3] = {};         ///< World space, metres.
  /// Yaw kept when the target is straight above or below, or degenerate (e.g. the last
  /// frame's). Null: 0.
  const float* fallback_yaw = nullptr;

  float* head_yaw =
      nullptr;  ///< The head's share, within the limits (exactly a limit when clamped).
  float* head_pitch = nullptr;  ///< > 0 up.
  float* eye_yaw = nullptr;     ///< The eyes' share (eye-in-head), within their range.
  float* eye_pitch = nullptr;
  /// The head's rotation in parent space: YawPitchRotation(head_yaw, head_pitch, axes),
  /// w x y z.
  float* head_rotation[4] = {};
  /// Bits of LookAtBatchFlag.
  uint8_t* flags = nullptr;
};

enum LookAtBatchFlag : uint8_t {
  kLookAtReachable = 1,  ///< The head needed no limit (SolveLookAtYawPitch's `reachable`).
  kLookAtOnTarget = 2,   ///< Head and eyes together point at the target.
  kLookAtVertical = 4,   ///< Straight above or below the pivot: yaw is the fallback.
  kLookAtDegenerate =
      8,  ///< No direction (target at the pivot, bad input): angles from the fallback yaw.
};

/// What every head of a batch shares.
struct LookAtBatchSettings {
  animation::HeadAxes axes;        ///< Neutral forward/up in the parent's space.
  animation::LookAtLimits limits;  ///< The head's (neck's) limits.
  /// The eyes' range and the split's thresholds (eye_yaw_limit, eye_pitch_up_limit,
  /// eye_pitch_down_limit, eyes_only_amplitude, eye_settle_offset).
  animation::GazeParams gaze;
  float min_distance = 1e-4f;  ///< Targets closer to the pivot have no direction. [Limit: > 0]
};

/// Solves every head of `batch`. False (and nothing written) when a column is missing or a
/// setting is invalid (axes not unit and perpendicular, limits out of their ranges, a
/// non-positive eye range or min_distance, thresholds out of order). Never allocates.
bool SolveLookAtBatch(const LookAtBatchSettings& settings, const LookAtBatch& batch);

/// The same on lanes of one width: 1 (plain floats), 4 (SSE2) or 8 (AVX2), for the tests
/// that compare them. False, and nothing done, when this build or CPU lacks that width.
bool SolveLookAtBatchOn(int width, const LookAtBatchSettings& settings, const LookAtBatch& batch);

}  // namespace enliven::runtime
