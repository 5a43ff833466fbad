// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include "enliven/animation/rig.h"

namespace enliven::animation {

/// The built-in character: a stylized head and upper body generated in code, with the
/// canonical skeleton (bone_names.h) and ARKit-named facial morph targets, skinned.
/// Needs no file. Deterministic: the same description on every call and platform. Made
/// once per process (the first call generates it, later ones copy it); thread safe.
RigDesc MakeDefaultCharacterDesc();

}  // namespace enliven::animation
