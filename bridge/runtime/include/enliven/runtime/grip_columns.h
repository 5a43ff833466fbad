// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The grip in columns, 8 characters to a block (character i in lane i % 8 of block i / 8):
// what animation::GripState holds for each, the inputs its pass finds for a run, and what
// the body stage reads of a run (each hand's effective tension, and the sine and cosine
// of each finger joint's half curl, the pose's quaternion parts). The grip pass
// (grip_pass.h) computes a block one instruction per 8 (AVX2) or 4 (SSE2) characters.

#include <cstdint>

#include "enliven/animation/grip.h"
#include "enliven/animation/grip_layout.h"
#include "enliven/animation/noise.h"

namespace enliven::runtime {

/// Characters per block of the grip pass.
inline constexpr int kGripBlock = 8;
/// Finger joints per character: GripOutput::curl_rad flattened ([hand][finger][joint]).
inline constexpr int kGripCurls =
    animation::kGripHandCount * animation::kGripFingerCount * animation::kGripJointCount;

/// The grip of 8 characters.
struct GripBlock {
  static constexpr int W = kGripBlock;
  static constexpr int kGroups = animation::grip_layout::kGroupCount;
  static constexpr int kHands = animation::kGripHandCount;
  // State: GripState, field by field (see there for what each means).
  double t[W] = {};
  uint64_t key[W] = {};
  float cycle_hz[kHands][W] = {}, cycle_phase[kHands][W] = {}, wander_phase[kHands][W] = {};
  float finger_phase[animation::grip_layout::kFingerLanes][W] = {};
  float tension[kHands][W] = {}, hold[kHands][W] = {}, hold_tension[kHands][W] = {};
  uint8_t primed[W] = {};
  /// Each group's hash cache (NoiseHashCache): the cell of its first hash, and the low and
  /// high 32 bits of the hashes of that cell and the next two, as the pass reads them.
  uint64_t cell[kGroups][W];
  uint32_t hash[kGroups][3][2][W] = {};
  /// The pass's inputs of the last run: each group's position in its cell.
  float t0[kGroups][W] = {};
  // Outputs of the last run.
  float effective_tension[kHands][W] = {};  ///< GripOutput::effective_tension.
  /// sin and cos of half of each curl (animation::SinCosHalfCurl), by flattened curl.
  float sin_half[kGripCurls][W] = {};
  float cos_half[kGripCurls][W];

  GripBlock() {
    for (auto& g : cell)
      for (uint64_t& c : g) c = animation::NoiseHashCache{}.cell;
    for (auto& row : cos_half)
      for (float& c : row) c = 1.0f;
  }
};

/// One character's state into lane `lane` of `b` (its outputs at rest), and back.
void SetGripLane(const animation::GripState& state, GripBlock& b, int lane);
animation::GripState GripLane(const GripBlock& b, int lane);
/// Everything of lane `from` of `a` into lane `to` of `b`.
void CopyGripLane(const GripBlock& a, int from, GripBlock& b, int to);

}  // namespace enliven::runtime
