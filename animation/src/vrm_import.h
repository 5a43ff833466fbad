// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// The VRM parts of a glTF file that binding uses: the humanoid map, the expressions
// (VRM 0.x blend shape groups) and the look-at description. Private to the importer.
// VRM 0.x: github.com/vrm-c/vrm-specification specification/0.0; VRM 1.0: specification/
// VRMC_vrm-1.0 (humanoid.md, expressions.md, lookAt.md).

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "enliven/animation/rig.h"

namespace enliven::animation::gltf {

/// Fills `source`'s humanoid, expressions and look_at from the file's `VRMC_vrm` (VRM 1.0,
/// preferred when both are present) or `VRM` (0.x) extension, and sets `source->format`.
/// Leaves them empty for a plain glTF. `bones` are the rig's bones (Bone::node maps a node
/// to its bone name); `mesh_targets[m]` are the rig morph names of mesh m's targets.
/// Members of the wrong type or indices out of range are skipped with a note in
/// `source->notes`; this never fails.
void ReadVrm(const tinygltf::Model& model, const std::vector<Bone>& bones,
             const std::vector<std::vector<std::string>>& mesh_targets, RigSource* source);

}  // namespace enliven::animation::gltf
