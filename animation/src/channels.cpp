// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/animation/channels.h"

#include <array>

namespace enliven::animation {
namespace {

constexpr std::array<std::string_view, kMorphChannelCount> kMorphNames = {
#define ENLIVEN_X(id, name) name,
    ENLIVEN_MORPH_CHANNELS(ENLIVEN_X)
#undef ENLIVEN_X
};

constexpr std::array<std::string_view, kBoneRoleCount> kBoneNames = {
#define ENLIVEN_X(id, name) name,
    ENLIVEN_BONE_ROLES(ENLIVEN_X)
#undef ENLIVEN_X
};

}  // namespace

std::string_view MorphChannelName(MorphChannel channel) {
  const auto i = static_cast<size_t>(channel);
  return i < kMorphNames.size() ? kMorphNames[i] : std::string_view{};
}

std::string_view BoneRoleName(BoneRole role) {
  const auto i = static_cast<size_t>(role);
  return i < kBoneNames.size() ? kBoneNames[i] : std::string_view{};
}

std::optional<MorphChannel> FindMorphChannel(std::string_view name) {
  for (size_t i = 0; i < kMorphNames.size(); ++i)
    if (kMorphNames[i] == name) return static_cast<MorphChannel>(i);
  return std::nullopt;
}

std::optional<BoneRole> FindBoneRole(std::string_view name) {
  for (size_t i = 0; i < kBoneNames.size(); ++i)
    if (kBoneNames[i] == name) return static_cast<BoneRole>(i);
  return std::nullopt;
}

}  // namespace enliven::animation
