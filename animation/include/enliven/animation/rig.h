// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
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
  int32_t node = -1;    ///< The glTF node it was read from; -1 for rigs made in code.
};

/// What kind of file a rig came from.
enum class RigFormat : uint8_t {
  kCode = 0,  ///< Built in code (RigDesc by hand, the built-in character).
  kGltf,      ///< Plain glTF 2.0.
  kVrm0,      ///< VRM 0.x (the `VRM` extension).
  kVrm1,      ///< VRM 1.0 (`VRMC_vrm`).
};

/// One entry of a VRM humanoid map. `role` is spelt as VRM 1.0 spells it ("hips",
/// "leftThumbMetacarpal"); VRM 0.x names are converted on import (its thumbProximal /
/// thumbIntermediate / thumbDistal become thumbMetacarpal / thumbProximal / thumbDistal).
struct HumanoidBone {
  std::string role;
  std::string bone;  ///< The rig bone's name.
};

/// How an expression treats the blink, look-at or mouth expressions while it is active
/// (VRM 1.0 override*; VRM 0.x has none).
enum class ExpressionOverride : uint8_t { kNone = 0, kBlock, kBlend };

/// One morph target an expression moves, and by how much at expression weight 1.
struct MorphBind {
  std::string morph;     ///< The rig morph's name.
  float weight = 1.0f;   ///< [0, 1] (VRM 0.x's 0..100 is divided by 100 on import).
};

/// A named expression of the file (a VRM 1.0 expression, a VRM 0.x blend shape group).
struct RigExpression {
  /// VRM 1.0 preset names for presets ("happy", "angry", "sad", "relaxed", "surprised",
  /// "blink", "blinkLeft", "blinkRight", "lookUp", "lookDown", "lookLeft", "lookRight",
  /// "aa", "ih", "ou", "ee", "oh", "neutral"); VRM 0.x presets are converted (joy -> happy,
  /// sorrow -> sad, fun -> relaxed, a -> aa, blink_l -> blinkLeft, lookup -> lookUp ...).
  /// Custom expressions keep their own name.
  std::string name;
  bool preset = false;
  std::vector<MorphBind> binds;
  bool is_binary = false;  ///< Weights snap to 0 or 1 (at 0.5).
  ExpressionOverride override_blink = ExpressionOverride::kNone;
  ExpressionOverride override_look_at = ExpressionOverride::kNone;
  ExpressionOverride override_mouth = ExpressionOverride::kNone;
};

/// A VRM look-at range map: eye angle `input_max_deg` gives `output_scale` (degrees of
/// bone rotation for type kBone, expression weight for kExpression).
struct LookAtRangeMap {
  float input_max_deg = 90.0f;
  float output_scale = 1.0f;
};

enum class LookAtType : uint8_t { kNone = 0, kBone, kExpression };

/// The file's look-at description (VRM 1.0 lookAt; VRM 0.x firstPerson).
struct RigLookAt {
  LookAtType type = LookAtType::kNone;
  /// The eyes' point relative to the head bone, as the file gives it, model units. VRM 1.0
  /// offsetFromHeadBone is a position in the head bone's local space (lookAt.md, "LookAt
  /// space"). VRM 0.x firstPersonBoneOffset is relative to firstPersonBone (meant to be the
  /// head; a note says when it is not) and kept exactly as written: 0.x models face -Z
  /// where 1.0 models face +Z, and exporters differ in which axes they wrote the offset in,
  /// so nothing is flipped here (Godette_vrm's (0, 0.146, 0.122) puts the eyes at +z).
  bool has_offset = false;
  glm::vec3 offset_from_head{0.0f};
  LookAtRangeMap horizontal_inner, horizontal_outer, vertical_down, vertical_up;
};

/// A node that shows morph targets, and which rig morph each of its targets is.
struct MorphMesh {
  std::string node;                  ///< The node's name (for reports), maybe empty.
  int32_t node_index = -1;           ///< glTF node index.
  int32_t mesh_index = -1;           ///< glTF mesh index.
  std::vector<std::string> targets;  ///< Rig morph name per target, in the mesh's order.
  bool skinned = false;              ///< The node has a skin.
  /// For a mesh that is not skinned: the node's own bone when it is one, else the nearest
  /// ancestor that is a bone ("" if none), i.e. the bone it moves with rigidly.
  std::string attached_bone;
};

/// What a file said beyond bones and morph names: kept for binding, the binding report
/// and baking back onto the file. Empty for rigs made in code.
struct RigSource {
  RigFormat format = RigFormat::kCode;
  std::string path;  ///< The file read ("" from memory or code); a bake writes it back.
  std::vector<HumanoidBone> humanoid;
  std::vector<RigExpression> expressions;
  RigLookAt look_at;
  std::vector<MorphMesh> morph_meshes;
  std::vector<std::string> extensions_used;  ///< The file's extensionsUsed.
  /// What the importer did that a user may want to know ("EXT_meshopt_compression:
  /// decoded", "KHR_draco_mesh_compression: geometry not decoded, not needed to bind",
  /// "requires extension X, which Enliven does not decode ...", VRM members of the wrong
  /// type that were skipped).
  std::vector<std::string> notes;
};

/// The editable description a Rig is built from (by code, by the built-in character, or
/// by the glTF importer). Bones may come in any order; Rig::Build sorts parents first.
struct RigDesc {
  std::string name;
  std::vector<Bone> bones;
  std::vector<std::string> morph_names;  ///< Unique morph-target names.
  /// Optional skinned geometry (bake only). Shared and immutable: copying a desc or a rig
  /// (the built-in character's is ~31 MB of morph deltas) copies a pointer, not the mesh.
  std::shared_ptr<const MeshData> mesh;
  RigSource source;                      ///< What the file said (glTF/VRM imports).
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
  const MeshData* mesh() const { return mesh_.get(); }
  /// The same mesh, shared (null without one): a desc made from this rig needs no copy.
  const std::shared_ptr<const MeshData>& shared_mesh() const { return mesh_; }
  const RigSource& source() const { return source_; }

  /// Exact-name lookups; -1 when absent. For binding and tools, never per frame.
  int32_t FindBone(std::string_view name) const;
  int32_t FindMorph(std::string_view name) const;

  /// Model-space rest transform of every bone, as 4x4 matrices (parents-first order).
  std::vector<glm::mat4> RestModelMatrices() const;

 private:
  std::string name_;
  std::vector<Bone> bones_;
  std::vector<std::string> morph_names_;
  std::shared_ptr<const MeshData> mesh_;
  RigSource source_;
};

}  // namespace enliven::animation
