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

/// Binds every role and channel in stages; a stage only fills what earlier ones left:
///  1. `overrides` (kBindNone, or an index past the rig's bones, leaves it unbound);
///  2. the file's VRM humanoid map (its role names are Enliven's; its upperChest is the
///     chest when it names no chest);
///  3. exact names (BoneRoleName, MorphChannelName);
///  4. naming conventions: Mixamo (with or without "mixamorig:", "mixamorig1:",
///     "mixamorig_"), Ready Player Me, VRoid, Blender (rigify and plain), Unreal, Unity's
///     humanoid display names, RobotExpressive; ignoring case, separators, namespaces
///     ("a:b", "Armature|b") and how and where the side is marked. A match must lie below
///     the bone of the nearest bound role above its own (a chest below the spine). Finger
///     joints bind in chain order, so thumb 1, 2, 3 are metacarpal, proximal, distal and
///     Mixamo's 4th (the tip end) stays unbound. Face channels take ARKit spellings only
///     ("eyeBlink_L", "EyeBlinkLeft", "eye_blink_left", "blendShape1.eyeBlinkLeft",
///     "ARKit_eyeBlinkLeft"); other morphs are left for a mapping file;
///  5. structure: the spine is the hips' child towards the neck, the chest the neck's
///     parent (else the shoulders'), an eye a bone below the head with "eye" and a side in
///     its name, a hand the middle finger's parent when that is not the lower arm.
/// A bone (morph) is bound to one role (channel) at most: the earlier stage wins, then
/// the earlier role in BoneRole (MorphChannel) order; a name stage then tries its next
/// candidate. Runs once per rig; linear in bones per role.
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

/// Finds the rig's facing from its rest pose in model space (Rig::RestModelMatrices, so
/// every ancestor's rest rotation and scale counts): its left is the mean right-to-left
/// direction of the bound eyes, shoulders, upper arms and hands and of the upper legs and
/// feet found by name; up is hips to head when that is within 60 deg of +Y, else +Y (a
/// quadruped's head is ahead of its hips, not above); forward = left x up, as glTF's
/// character faces +Z with +Y up and its left at +X; up is then made orthogonal to
/// forward (kGeometry). Without such pairs, VRM's rule (kVrm), else +Z (kDefault). Where
/// the geometry and VRM's rule disagree (a turned VRM), the geometry wins.
RigFacing DetectFacing(const Rig& rig, const RigBinding& binding);

}  // namespace enliven::animation
