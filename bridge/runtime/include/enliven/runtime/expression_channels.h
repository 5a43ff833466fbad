// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The channels that channel expressions can name, the same for every rig (bones by role,
// morphs by ARKit name), with a fixed id layout so that reading and writing a channel of a
// character is index arithmetic, never a name look-up.

#include "enliven/animation/channels.h"
#include "enliven/animation/expressions.h"
#include "enliven/animation/transform.h"
#include "enliven/runtime/pose_buffers.h"

namespace enliven::runtime {

enum class BoneComponent : int32_t {
  kRotX, kRotY, kRotZ,  // degrees, XYZ Euler of the offset from rest
  kTx, kTy, kTz,        // metres, offset from rest
  kScale,               // uniform scale (reads the mean, writes all three)
  kSx, kSy, kSz,
  kCount
};
inline constexpr int32_t kBoneComponentCount = static_cast<int32_t>(BoneComponent::kCount);

/// Read-only state channels after the bones and morphs.
enum class StateChannel : int32_t {
  kTime,             ///< "time": the character's seconds
  kBreathRate,       ///< "breath.rate": breaths per minute
  kBreathPhase,      ///< "breath.phase": 0..1, 0 = start of inhalation
  kBreathLung,       ///< "breath.lung": 0..1 lung-volume-like wave
  kGripLeft,         ///< "grip.left": effective tension of the left hand
  kGripRight,        ///< "grip.right"
  kCount
};

inline constexpr int32_t kBoneChannelBase = 0;
inline constexpr int32_t kMorphChannelBase = animation::kBoneRoleCount * kBoneComponentCount;
inline constexpr int32_t kStateChannelBase = kMorphChannelBase + animation::kMorphChannelCount;
inline constexpr int32_t kExpressionChannelCount =
    kStateChannelBase + static_cast<int32_t>(StateChannel::kCount);

inline constexpr int32_t BoneChannel(animation::BoneRole role, BoneComponent c) {
  return kBoneChannelBase + static_cast<int32_t>(role) * kBoneComponentCount +
         static_cast<int32_t>(c);
}
inline constexpr int32_t MorphChannelId(animation::MorphChannel m) {
  return kMorphChannelBase + static_cast<int32_t>(m);
}
inline constexpr int32_t StateChannelId(StateChannel s) {
  return kStateChannelBase + static_cast<int32_t>(s);
}

/// The space, built once on first use (thread-safe).
const animation::ExpressionChannelSpace& ExpressionChannels();

/// Reads one bone component from an offset transform (rest-relative).
float ReadBoneComponent(const animation::Transform& offset, BoneComponent c);
/// Writes one bone component into bone `slot`'s offset (only the part it belongs to: a
/// rotation component rewrites the rotation alone).
void WriteBoneComponent(PoseBuffers& pose, uint32_t slot, BoneComponent c, float value);

}  // namespace enliven::runtime
