// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include "enliven/animation/channels.h"
#include "enliven/animation/rig.h"

namespace enliven::animation {

/// Enliven's channels resolved to one rig's morph and bone indices. Built once when a
/// character is created; the per-frame code only follows these indices.
struct RigBinding {
  std::array<int32_t, kMorphChannelCount> morph;  ///< Rig morph index, -1 when unbound.
  std::array<int32_t, kBoneRoleCount> bone;       ///< Rig bone index, -1 when unbound.
};

/// Matches channel and role names to the rig: exactly first, then ignoring case, a
/// namespace prefix ("mixamorig:Head", "Armature|head") and the "_L"/"_R", ".L"/".R"
/// suffixes common in exported ARKit sets ("eyeBlink_L" binds eyeBlinkLeft).
RigBinding BindRig(const Rig& rig);

}  // namespace enliven::animation
