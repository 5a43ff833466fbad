// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "enliven/animation/channels.h"
#include "enliven/animation/rig.h"

namespace enliven::animation {

/// How a channel or role came to be bound (for the binding report).
enum class BindSource : uint8_t {
  kNone = 0,    ///< Not bound.
  kExact,       ///< The rig uses Enliven's own name.
  kHumanoid,    ///< The file's VRM humanoid map names the bone.
  kName,        ///< A known naming convention (Mixamo, VRoid, Blender, ARKit spellings...).
  kStructure,   ///< Derived from the hierarchy (e.g. the chest is the spine's upper joint).
  kMapping,     ///< A mapping file or the caller said so.
};

/// Enliven's channels resolved to one rig's morph and bone indices. Built once when a
/// rig is added; the per-frame code only follows these indices.
struct RigBinding {
  std::array<int32_t, kMorphChannelCount> morph;  ///< Rig morph index, -1 when unbound.
  std::array<int32_t, kBoneRoleCount> bone;       ///< Rig bone index, -1 when unbound.
  std::array<BindSource, kMorphChannelCount> morph_source{};
  std::array<BindSource, kBoneRoleCount> bone_source{};
};

/// What the caller (a mapping file) fixes before automatic binding: per role and channel
/// kBindAuto (bind automatically), kBindNone (leave unbound) or a rig index.
inline constexpr int32_t kBindAuto = -2;
inline constexpr int32_t kBindNone = -1;
struct BindOverrides {
  std::array<int32_t, kMorphChannelCount> morph;
  std::array<int32_t, kBoneRoleCount> bone;
  BindOverrides() {
    morph.fill(kBindAuto);
    bone.fill(kBindAuto);
  }
};

/// Binds every role and channel: overrides first, then the file's VRM humanoid map, then
/// names (exactly, then by the naming conventions of Mixamo, Ready Player Me, VRoid,
/// Blender, Unreal and Unity, ignoring case, separators, namespace prefixes and side
/// markers; ARKit spellings such as "eyeBlink_L", "EyeBlinkLeft", "blendShape1.eyeBlinkLeft"),
/// then structure (a chest from the spine's upper joint). A bone is bound to one role
/// at most.
RigBinding BindRig(const Rig& rig, const BindOverrides& overrides = BindOverrides());

/// Which way a rig faces in its model space, and how that was found.
enum class FacingSource : uint8_t {
  kDefault = 0,  ///< Nothing to go by: glTF's +Z.
  kVrm,          ///< VRM's rule (0.x faces -Z, 1.0 faces +Z).
  kGeometry,     ///< From left/right pairs (eyes, shoulders, arms, legs) and up.
  kOverride,     ///< Set by a mapping file or the caller.
};
struct RigFacing {
  glm::vec3 forward{0.0f, 0.0f, 1.0f};  ///< Unit, model space.
  glm::vec3 up{0.0f, 1.0f, 0.0f};       ///< Unit, model space, orthogonal to forward.
  FacingSource source = FacingSource::kDefault;
};

/// Finds the rig's facing from its format and rest pose (model space).
RigFacing DetectFacing(const Rig& rig, const RigBinding& binding);

}  // namespace enliven::animation
