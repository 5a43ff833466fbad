// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// glTF 2.0 import and export. tinygltf stays inside the .cpp files: no runtime header
// includes it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "enliven/animation/recording.h"
#include "enliven/animation/rig.h"

namespace enliven::animation {

/// What kind of failure a load was, for callers that map it to their own codes.
enum class GltfErrorKind : uint8_t {
  kNone,
  kIo,           ///< The file could not be opened or read.
  kInvalid,      ///< Not a readable glTF 2.0 file.
  kUnsupported,  ///< Valid, but requires an extension the importer does not support.
};

/// Reads a .gltf or .glb file (chosen by content, not extension) into a rig description:
/// the node hierarchy of the default scene's skin joints (or all nodes when there is no
/// skin) as bones, morph-target names from every mesh (mesh.extras.targetNames, else the
/// accessor names), de-duplicated. Returns false with a message naming the file on error.
/// `kind`, when non-null, says what kind of failure it was (kNone on success).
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
bool WriteAnimatedSourceGlb(const Rig& rig, const Recording& recording,
                            const std::string& out_path, std::string* error);
bool WriteAnimatedSourceGlbMemory(const Rig& rig, const Recording& recording,
                                  std::vector<uint8_t>* out, std::string* error);

}  // namespace enliven::animation
