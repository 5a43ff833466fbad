// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// An engine's channel order, given once per rig (enl_channel_map_create) and resolved then:
// per engine morph slot the weight of the pose to copy, per engine bone slot the driven bone
// to read or "rest", so that reading many characters (enl_read_poses) is a gather with no
// search and no name.

#include <cstdint>
#include <vector>

#include "enliven/animation/transform.h"
#include "enliven/enliven.h"
#include "enliven/runtime/allocator.h"
#include "runtime_names.h"

namespace enliven::bridge {

struct ChannelMap {
  template <typename T>
  using Vec = std::vector<T, HookAllocator<T>>;

  static constexpr int32_t kUntouched = -1;  ///< The engine slot is left as it is.
  static constexpr int32_t kRest = -2;       ///< A rig bone the character does not drive.
  /// Slots per map, morphs and bones each. [Limit: 0..65536]
  static constexpr uint32_t kMaxSlots = 65536;

  enl_rig rig{};        ///< Checked alive at every read: a map of a destroyed rig is stale.
  Vec<int32_t> morphs;  ///< Per engine morph slot: index in PoseBuffers::weights, or kUntouched.
  /// Per engine bone slot: index in PoseBuffers::offsets (the driven slot), kRest or kUntouched.
  Vec<int32_t> bones;
  /// Per engine bone slot: the rig bone's rest transform, parent space (identity when
  /// untouched), copied so that a read touches no rig memory.
  Vec<animation::Transform> rest;

  explicit ChannelMap(const Hooks* hooks)
      : morphs(HookAllocator<int32_t>(hooks)),
        bones(HookAllocator<int32_t>(hooks)),
        rest(HookAllocator<animation::Transform>(hooks)) {}
  uint32_t morph_count() const { return static_cast<uint32_t>(morphs.size()); }
  uint32_t bone_count() const { return static_cast<uint32_t>(bones.size()); }
};

/// Resolves an engine's table against a rig. `morph_index` and `bone_index` hold, per engine
/// slot, the rig's morph (enl_character_get_morph_name numbering) or bone (enl_rig_get_bone
/// numbering) index or -1, already checked to be in range. May throw bad_alloc (out is then
/// unchanged).
void ResolveChannelMap(const RigEntry& rig, enl_rig handle, const int32_t* morph_index,
                       uint32_t morph_count, const int32_t* bone_index, uint32_t bone_count,
                       ChannelMap* out);

/// One character's rows of a bulk read (ozz job pattern): copies the pose through the map
/// into the rows that are not null. Never allocates, throws or locks.
struct PoseGatherJob {
  const ChannelMap* map = nullptr;
  const PoseBuffers* pose = nullptr;  ///< A character on the map's rig.
  bool local = true;                  ///< ENL_BONE_SPACE_LOCAL; false: OFFSET.
  float* weights = nullptr;           ///< map->morph_count() floats, or null.
  float* rotations = nullptr;         ///< 4 per bone slot (x y z w), or null.
  float* translations = nullptr;      ///< 3 per bone slot, or null.
  float* scales = nullptr;            ///< 3 per bone slot, or null.

  /// The map's slots fit the pose (the C API checks the rig instead; tests use this).
  bool Validate() const;
  void Run() const;
};

}  // namespace enliven::bridge
