// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace enliven::animation {

/// A bone's local transform in its parent's space: scale, then rotate, then translate
/// (the glTF node TRS convention). Units: metres; rotation a unit quaternion.
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
};

/// A bone's full local transform from its rest transform and Enliven's offset from rest:
/// translations add, the offset rotation applies after rest (in the bone's own rest
/// frame), scales multiply. This is the convention of the C API's ENL_BONE_SPACE_OFFSET.
inline Transform ApplyOffset(const Transform& rest, const Transform& offset) {
  Transform local;
  local.translation = rest.translation + offset.translation;
  local.rotation = glm::normalize(rest.rotation * offset.rotation);
  local.scale = rest.scale * offset.scale;
  return local;
}

/// The inverse of ApplyOffset: the offset that turns `rest` into `local`.
inline Transform OffsetFromRest(const Transform& rest, const Transform& local) {
  Transform offset;
  offset.translation = local.translation - rest.translation;
  offset.rotation = glm::normalize(glm::inverse(rest.rotation) * local.rotation);
  offset.scale = local.scale / rest.scale;
  return offset;
}

}  // namespace enliven::animation
