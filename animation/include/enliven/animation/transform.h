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

}  // namespace enliven::animation
