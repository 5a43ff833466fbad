// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/expression_channels.h"

#include <string>

#include <glm/gtc/quaternion.hpp>

namespace enliven::runtime {
namespace {

constexpr const char* kComponentNames[kBoneComponentCount] = {
    "rotX", "rotY", "rotZ", "tx", "ty", "tz", "scale", "sx", "sy", "sz"};
constexpr const char* kStateNames[static_cast<int>(StateChannel::kCount)] = {
    "time", "breath.rate", "breath.phase", "breath.lung", "grip.left", "grip.right"};

animation::ExpressionChannelSpace Build() {
  animation::ExpressionChannelSpace space;
  for (int r = 0; r < animation::kBoneRoleCount; ++r)
    for (int c = 0; c < kBoneComponentCount; ++c)
      space.Add(std::string(animation::BoneRoleName(static_cast<animation::BoneRole>(r))) + "." +
                    kComponentNames[c],
                true);
  for (int m = 0; m < animation::kMorphChannelCount; ++m)
    space.Add(std::string(animation::MorphChannelName(static_cast<animation::MorphChannel>(m))),
              true);
  for (const char* s : kStateNames) space.Add(s, false);
  return space;
}

constexpr float kRadToDeg = 57.29577951308232f;
constexpr float kDegToRad = 0.017453292519943295f;

}  // namespace

const animation::ExpressionChannelSpace& ExpressionChannels() {
  static const animation::ExpressionChannelSpace space = Build();
  return space;
}

float ReadBoneComponent(const animation::Transform& offset, BoneComponent c) {
  switch (c) {
    case BoneComponent::kRotX: return glm::eulerAngles(offset.rotation).x * kRadToDeg;
    case BoneComponent::kRotY: return glm::eulerAngles(offset.rotation).y * kRadToDeg;
    case BoneComponent::kRotZ: return glm::eulerAngles(offset.rotation).z * kRadToDeg;
    case BoneComponent::kTx: return offset.translation.x;
    case BoneComponent::kTy: return offset.translation.y;
    case BoneComponent::kTz: return offset.translation.z;
    case BoneComponent::kScale:
      return (offset.scale.x + offset.scale.y + offset.scale.z) * (1.0f / 3.0f);
    case BoneComponent::kSx: return offset.scale.x;
    case BoneComponent::kSy: return offset.scale.y;
    case BoneComponent::kSz: return offset.scale.z;
    case BoneComponent::kCount: break;
  }
  return 0.0f;
}

void WriteBoneComponent(PoseBuffers& pose, uint32_t slot, BoneComponent c, float value) {
  switch (c) {
    case BoneComponent::kRotX:
    case BoneComponent::kRotY:
    case BoneComponent::kRotZ: {
      glm::vec3 e = glm::eulerAngles(pose.rotations[slot]);
      e[static_cast<int>(c) - static_cast<int>(BoneComponent::kRotX)] = value * kDegToRad;
      pose.rotations[slot] = glm::quat(e);
      return;
    }
    // (The set made the slot movable when it was given to the character.)
    case BoneComponent::kTx: pose.translation_at(slot).x = value; return;
    case BoneComponent::kTy: pose.translation_at(slot).y = value; return;
    case BoneComponent::kTz: pose.translation_at(slot).z = value; return;
    case BoneComponent::kScale: pose.scale_at(slot) = glm::vec3(value); return;
    case BoneComponent::kSx: pose.scale_at(slot).x = value; return;
    case BoneComponent::kSy: pose.scale_at(slot).y = value; return;
    case BoneComponent::kSz: pose.scale_at(slot).z = value; return;
    case BoneComponent::kCount: return;
  }
}

}  // namespace enliven::runtime
