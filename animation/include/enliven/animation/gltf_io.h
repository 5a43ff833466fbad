// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// glTF 2.0 import and export. tinygltf stays inside the .cpp files: no runtime header
// includes it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "enliven/animation/recording.h"
#include "enliven/animation/rig.h"

namespace enliven::animation {

/// What kind of failure a load was, for callers that map it to their own codes.
enum class GltfErrorKind : uint8_t {
  kNone,
  kIo,           ///< The file could not be opened or read (missing, a directory, no access).
  kInvalid,      ///< Not a readable glTF 2.0 file (bad container, JSON, version or indices).
  kUnsupported,  ///< Valid, but something the importer does not do. No load reports it today:
                 ///< unknown required extensions are noted in RigSource::notes instead.
  kOutOfMemory,  ///< An allocation failed while reading.
};

/// Reads a .gltf, .glb or .vrm file (chosen by content, not extension) into a rig
/// description: the node hierarchy of the skin joints (or the default scene's nodes when
/// there is no skin) as bones, morph-target names from every mesh (mesh.extras.targetNames,
/// else the accessor names), de-duplicated, and in `source` what VRM 0.x / 1.0 says
/// (humanoid, expressions, look-at). Only nodes, skins and names are needed, so no required
/// extension stops a load: EXT_meshopt_compression buffers are decoded, others are noted in
/// `source.notes`. Never throws. Returns false with a message naming the file and the
/// problem (the OS reason, the index out of range, the truncated chunk ...); `out` is then
/// untouched. `kind`, when non-null, says what kind of failure it was (kNone on success).
/// Thread-safe for distinct outputs.
bool LoadRigDescFromGltfFile(const std::string& path, RigDesc* out, std::string* error,
                             GltfErrorKind* kind = nullptr);
bool LoadRigDescFromGltfMemory(std::span<const uint8_t> bytes, RigDesc* out,
                               std::string* error, GltfErrorKind* kind = nullptr);

/// Writes `rig` (which must carry a mesh) as a binary glTF: mesh, skin, morph targets and,
/// when `recording` is non-null and has frames, one animation whose channels carry the
/// recorded morph weights and bone transforms (linear interpolation, times in seconds).
bool WriteGlbFile(const Rig& rig, const Recording* recording, const std::string& path,
                  std::string* error);
bool WriteGlbMemory(const Rig& rig, const Recording* recording, std::vector<uint8_t>* out,
                    std::string* error);

/// Bakes `recording` onto the file `rig` was loaded from (rig.source().path): writes that
/// model as a binary glTF with one animation added, named "Enliven" (or "Enliven 2" ... when
/// the name is taken), whose LINEAR channels carry the translation, rotation and scale of
/// every recorded bone that came from a node, and the weights of every node in
/// rig.source().morph_meshes (all of its targets; a target the rig does not drive keeps the
/// mesh's default weight). Everything else the file holds (meshes, materials, textures,
/// skins, extensions, extras, animations) is kept as written; the only other edits are
/// those a valid animated .glb needs: an animated node's `matrix` becomes the same
/// translation, rotation and scale, and the result is one self-contained .glb: buffer 0
/// becomes the BIN chunk, the data of every other buffer with a URI (a .gltf's .bin, data
/// URIs) moves into it (their buffer views re-pointed), the animation data is appended to it,
/// and external images become data URIs. A meshopt fallback buffer 0 stays empty; buffers
/// then become data URIs and the animation gets a buffer of its own. With no frames, or
/// nothing to animate, the model is written without an animation.
/// Returns false with a message on any failure (unreadable source, a source that no longer
/// matches the rig, an invalid recording); never throws.
/// `added_animation`, when non-null, says whether the animation was added (it is then the
/// file's last).
bool WriteAnimatedSourceGlb(const Rig& rig, const Recording& recording,
                            const std::string& out_path, std::string* error);
bool WriteAnimatedSourceGlbMemory(const Rig& rig, const Recording& recording,
                                  std::vector<uint8_t>* out, std::string* error,
                                  bool* added_animation = nullptr);

/// One character of a scene: its animated binary glTF (as the writers above make it), the
/// name of the node that places it, and where.
struct SceneCharacter {
  std::span<const uint8_t> glb;
  std::string name;
  glm::mat4 world{1.0f};            ///< The character's root in the scene (world space).
  bool recorded_animation = false;  ///< The file's last animation is its recording.
};

/// Writes several characters into one binary glTF scene: each file's nodes, meshes,
/// materials, textures, skins and animations are appended (every index shifted), its scene's
/// roots hang under a node named after the character carrying `world` as its matrix, and the
/// recorded animations become one, "Enliven", so that every character plays at once; the
/// files' other animations are kept as they were. The BIN chunks join into one, identical
/// buffer views (one model's mesh in several characters) stored once. Document-level
/// extensions (VRM, VRMC_vrm: one avatar's humanoid and expressions) are left out, and
/// extensionsUsed keeps the names still used. Returns false with a message; never throws.
bool WriteSceneGlbMemory(std::span<const SceneCharacter> characters, std::vector<uint8_t>* out,
                         std::string* error);
bool WriteSceneGlbFile(std::span<const SceneCharacter> characters, const std::string& path,
                       std::string* error);

}  // namespace enliven::animation
