// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace enliven::animation {

/// One morph target: per-vertex offsets added to the base mesh at weight 1.
struct MorphTarget {
  std::string name;                       ///< ARKit name for the built-in character.
  std::vector<glm::vec3> position_deltas;  ///< One per vertex, metres, bind space.
  std::vector<glm::vec3> normal_deltas;    ///< One per vertex (may be empty).
};

/// A skinned triangle mesh in bind pose. Only needed to bake a viewable file; the
/// per-frame runtime never touches it.
struct MeshData {
  std::vector<glm::vec3> positions;  ///< Bind pose, model space, metres (+Y up, +Z forward).
  std::vector<glm::vec3> normals;    ///< Unit length, one per vertex.
  std::vector<glm::vec4> colors;     ///< Linear RGBA per vertex (glTF COLOR_0); may be empty.
  std::vector<glm::u16vec4> joints;  ///< Up to four rig bone indices per vertex.
  std::vector<glm::vec4> weights;    ///< Skin weights matching `joints`, summing to 1.
  std::vector<uint32_t> indices;     ///< Triangle list, counter-clockwise front faces.
  /// Morph targets in the same order as the rig's morph names.
  std::vector<MorphTarget> targets;

  size_t vertex_count() const { return positions.size(); }
};

}  // namespace enliven::animation
