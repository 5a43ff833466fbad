// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "enliven/animation/mesh.h"
#include "enliven/animation/transform.h"

namespace enliven::animation {

/// One bone of a rig.
struct Bone {
  std::string name;
  int32_t parent = -1;  ///< Index of the parent bone, -1 for a root. Always < own index.
  Transform rest;       ///< Rest (bind) local transform in the parent's space.
};

/// The editable description a Rig is built from (by code, by the built-in character, or
/// by the glTF importer). Bones may come in any order; Rig::Build sorts parents first.
struct RigDesc {
  std::string name;
  std::vector<Bone> bones;
  std::vector<std::string> morph_names;  ///< Unique morph-target names.
  std::optional<MeshData> mesh;          ///< Optional skinned geometry (bake only).
};

/// An immutable rig: bones with parents and rest transforms, morph targets by name.
/// Built once; shared read-only by any number of characters and threads.
class Rig {
 public:
  /// Validates `desc` (unique non-empty bone names, parents in range and acyclic,
  /// unique morph names, finite rest transforms, mesh arrays consistent) and builds the
  /// rig with bones ordered parents-first. On failure returns false and says why in
  /// `error`; `out` is untouched.
  static bool Build(RigDesc desc, Rig* out, std::string* error);

  const std::string& name() const { return name_; }
  std::span<const Bone> bones() const { return bones_; }
  std::span<const std::string> morph_names() const { return morph_names_; }
  const MeshData* mesh() const { return mesh_ ? &*mesh_ : nullptr; }

  /// Exact-name lookups; -1 when absent. For binding and tools, never per frame.
  int32_t FindBone(std::string_view name) const;
  int32_t FindMorph(std::string_view name) const;

  /// Model-space rest transform of every bone, as 4x4 matrices (parents-first order).
  std::vector<glm::mat4> RestModelMatrices() const;

 private:
  std::string name_;
  std::vector<Bone> bones_;
  std::vector<std::string> morph_names_;
  std::optional<MeshData> mesh_;
};

}  // namespace enliven::animation
