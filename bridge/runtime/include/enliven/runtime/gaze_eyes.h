// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The gaze stage's eyes in columns: the state its pose pass carries from frame to frame
// and what the pass finds, 8 characters to a block (gaze_pose_pass.h).

namespace enliven::runtime {

/// Characters per block of the gaze pose pass (8 lanes of AVX2, two steps of SSE2's 4).
inline constexpr int kGazeBlock = 8;

/// The eyes of 8 characters: their state from frame to frame, and what the pass found
/// this frame. The gaze stage keeps its characters' eyes in these blocks (character i in
/// lane i % 8 of block i / 8), so a block of 8 neighbours runs the pass on its own
/// columns, with nothing gathered or scattered. (Not over-aligned: the allocator hooks
/// promise 16 bytes, and the pass loads unaligned.)
struct GazeEyeBlock {
  static constexpr int W = kGazeBlock;
  // State, read and written by the pass.
  // A block made with GazeEyeBlock{} holds GazeFrame's defaults in every lane.
  float vergence[W];  ///< The angle between the eyes, rad.
  float eye_yaw[2][W], eye_pitch[2][W];  ///< Per eye, in the head (+ = the character's left).
  // Results of the pass.
  float lid_down[2][W], lid_up[2][W];  ///< The lid-eye coupling's eyeBlink and eyeWide shares.
  /// Where the eyes look (unit, mean of both), in P; GazeFrame's +Z before the first pass.
  float direction[3][W] = {{}, {}, {1, 1, 1, 1, 1, 1, 1, 1}};
  float eye_mid_now[3][W];  ///< The point between the eyes now, in P.
  // The stage's, from the pass's on_target.
  float time_on_target[W];  ///< Seconds the gaze has been on the target.
};

}  // namespace enliven::runtime
