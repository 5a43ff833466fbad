// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What several `enliven` subcommands share: opening a model as a rig.

#include <string>

#include "enliven/enliven.h"

namespace enliven::tool {

struct RigOptions {
  std::string model;    ///< A .gltf/.glb/.vrm path, or "builtin".
  std::string mapping;  ///< A mapping file, or "".
};

/// Creates a context and the rig of `o`; prints why and returns false on failure (nothing
/// is left to destroy then).
bool OpenRig(const RigOptions& o, enl_context** context, enl_rig* rig);

}  // namespace enliven::tool
