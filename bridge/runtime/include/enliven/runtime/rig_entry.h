// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// A rig as its characters use it: the rig, what bound to what, and the tables the stages
// index through. Immutable once built; characters share it.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "enliven/animation/binding.h"
#include "enliven/animation/rig.h"
#include "enliven/runtime/allocator.h"
#include "enliven/runtime/body_pose.h"
#include "enliven/runtime/face_retarget.h"
#include "enliven/runtime/gaze_binding.h"
#include "enliven/runtime/rig_mapping.h"

namespace enliven::runtime {

/// A rig shared by its characters: immutable once made.
struct RigEntry {
  animation::Rig rig;
  animation::RigBinding binding;
  animation::RigFacing facing;  ///< Which way the rig faces; each character starts so.
  /// Rig bone indices the pose carries: those every frame writes first, then role order
  /// (rig_entry.cpp).
  std::vector<int32_t> driven_bones;
  BodyBinding body;
  GazeBinding gaze;
  /// Weight index per MorphChannel: the rig's morph, or, when the rig lacks it, the
  /// channel's own slot after the rig's weights (morph count + channel), so the face
  /// write needs no branch and the retarget and expressions can still read the value.
  std::array<int32_t, animation::kMorphChannelCount> face_index{};
  /// Drives the rig's own expressions and morphs (VRM presets, mapped emotions); empty
  /// for rigs with ARKit targets and no mapping.
  FaceRetarget retarget;
  /// What bound to what, for enl_rig_get_binding_* and the command line.
  std::vector<BindingReportEntry> report;
  std::string report_text;  ///< FormatBindingReport of the above.
};

/// Why BuildRigEntry failed.
struct RigEntryError {
  enum class Kind : uint8_t { kNone, kInvalidRig, kInvalidMapping };
  Kind kind = Kind::kNone;
  std::string message;    ///< What was wrong, in a sentence.
  MappingError mapping;   ///< For kInvalidMapping: where in the mapping.
};

/// Builds `desc` into a rig, binds it (through `mapping`, or by name when null) and derives
/// the stages' tables. Returns null and fills `error` when the rig or the mapping is
/// refused. `warning` (may be null) gets what is worth telling the game but not fatal
/// (e.g. a rig that will not show blinks), empty when nothing is. Allocates through
/// `hooks`; may throw bad_alloc.
std::shared_ptr<const RigEntry> BuildRigEntry(animation::RigDesc desc, const RigMappingDesc* mapping,
                                              const Hooks* hooks, RigEntryError* error,
                                              std::string* warning);

}  // namespace enliven::runtime
