// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The idle noise in columns, 8 characters to a block (character i in lane i % 8 of block
// i / 8): what animation::IdleNoiseState holds for each and the inputs its pass finds for
// a run (IdleNoiseBlock, touched at the slow channels' rate), and apart from those its two
// outputs (IdleNoiseRows, touched every frame: where the last run headed, and this
// frame's), so that a frame streams 160 contiguous bytes per character and not the state
// around them. The noise pass (idle_noise_pass.h) computes a block's channels one
// instruction per 8 (AVX2) or 4 (SSE2) characters, and the body, gaze and face stages read
// this frame's noise from the rows, so nothing is gathered or scattered.

#include <cstddef>
#include <cstdint>

#include "enliven/animation/idle_noise.h"
#include "enliven/animation/idle_noise_layout.h"

namespace enliven::runtime {

/// Characters per block of the idle noise pass.
inline constexpr int kNoiseBlock = 8;

/// Rows of the outputs: IdleNoiseOutput's floats, in its order.
inline constexpr int kNoiseRows = sizeof(animation::IdleNoiseOutput) / sizeof(float);
static_assert(sizeof(animation::IdleNoiseOutput) == kNoiseRows * sizeof(float));
/// The first row of each of IdleNoiseOutput's fields (3 rows for a rotation).
enum NoiseRow : int {
  kNoiseHead = offsetof(animation::IdleNoiseOutput, head_rad) / sizeof(float),
  kNoiseNeck = offsetof(animation::IdleNoiseOutput, neck_rad) / sizeof(float),
  kNoiseChest = offsetof(animation::IdleNoiseOutput, chest_rad) / sizeof(float),
  kNoiseLeftShoulder = offsetof(animation::IdleNoiseOutput, left_shoulder_rad) / sizeof(float),
  kNoiseRightShoulder = offsetof(animation::IdleNoiseOutput, right_shoulder_rad) / sizeof(float),
  kNoiseBrowInnerUp = offsetof(animation::IdleNoiseOutput, brow_inner_up) / sizeof(float),
  kNoiseBrowDownLeft = offsetof(animation::IdleNoiseOutput, brow_down_left) / sizeof(float),
  kNoiseBrowDownRight = offsetof(animation::IdleNoiseOutput, brow_down_right) / sizeof(float),
  kNoiseSmileLeft = offsetof(animation::IdleNoiseOutput, mouth_smile_left) / sizeof(float),
  kNoiseSmileRight = offsetof(animation::IdleNoiseOutput, mouth_smile_right) / sizeof(float),
};

/// The idle noise's state of 8 characters.
struct IdleNoiseBlock {
  static constexpr int W = kNoiseBlock;
  static constexpr int kGroups = animation::idle_noise_layout::kGroupCount;
  // State: IdleNoiseState, field by field (see there for what each means).
  double s[W] = {};
  uint64_t key[W] = {};
  float phase[animation::idle_noise_layout::kLanes][W] = {};
  /// Each group's hash cache (NoiseHashCache): the cell of its first hash, and the low and
  /// high 32 bits of the hashes of that cell and the next two, as the pass reads them.
  uint64_t cell[kGroups][W];
  uint32_t hash[kGroups][3][2][W] = {};
  // The pass's inputs of the last run, lane by lane: each group's position in its cell
  // (the cell is cell[g]), and the drives' amplitudes.
  float t0[kGroups][W] = {};
  float amplitude[W] = {}, face_amplitude[W] = {};

  IdleNoiseBlock() {
    for (auto& g : cell)
      for (uint64_t& c : g) c = animation::NoiseHashCache{}.cell;
  }
};

/// The idle noise's outputs of 8 characters (the block of the same index's).
struct IdleNoiseRows {
  static constexpr int W = kNoiseBlock;
  float to[kNoiseRows][W] = {};   ///< The noise one span after the last run.
  float now[kNoiseRows][W] = {};  ///< This frame's, on its way to `to`.
};

/// One character's state into lane `lane` of `b` (its outputs in `rows` at rest), and back.
void SetNoiseLane(const animation::IdleNoiseState& state, IdleNoiseBlock& b,
                  IdleNoiseRows& rows, int lane);
animation::IdleNoiseState NoiseLane(const IdleNoiseBlock& b, int lane);
/// Everything of lane `from` of `a` and `ra` into lane `to` of `b` and `rb`.
void CopyNoiseLane(const IdleNoiseBlock& a, const IdleNoiseRows& ra, int from,
                   IdleNoiseBlock& b, IdleNoiseRows& rb, int to);

}  // namespace enliven::runtime
