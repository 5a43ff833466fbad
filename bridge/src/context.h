// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "channel_map.h"
#include "enliven/enliven.h"
#include "enliven/runtime/allocator.h"
#include "runtime_names.h"

/// The C API's context: allocator and logger hooks, the rig and channel-map tables, the
/// characters.
struct enl_context {
  enliven::runtime::Hooks hooks;
  enl_logger logger{};
  uint32_t max_rigs = 0;

  struct RigSlot {
    uint32_t generation = 0;
    std::shared_ptr<const enliven::runtime::RigEntry> rig;  // null: free
  };
  std::vector<RigSlot, enliven::runtime::HookAllocator<RigSlot>> rigs;
  enliven::runtime::CharacterPool characters;

  /// Channel maps alive at once (enl_channel_map_create). [Limit: 1024]
  static constexpr uint32_t kMaxChannelMaps = 1024;
  struct MapSlot {
    uint32_t generation = 0;
    bool alive = false;
    enliven::bridge::ChannelMap map;
  };
  std::vector<MapSlot, enliven::runtime::HookAllocator<MapSlot>> maps;

  enl_context(const enl_context_desc& desc, uint32_t max_characters);

  /// The rig behind a handle, or null.
  const std::shared_ptr<const enliven::runtime::RigEntry>* FindRig(enl_rig rig) const;
  /// Stores a rig; returns its handle id, 0 when the table is full.
  uint32_t AddRig(std::shared_ptr<const enliven::runtime::RigEntry> rig);
  void RemoveRig(enl_rig rig);

  /// The map behind a handle, or null. Its rig may be gone: FindRig(map->rig) says.
  const enliven::bridge::ChannelMap* FindMap(enl_channel_map map) const;
  /// Stores a map; returns its handle id, 0 when kMaxChannelMaps are alive. May throw
  /// bad_alloc (nothing is stored then).
  uint32_t AddMap(enliven::bridge::ChannelMap map);
  /// Frees a live map's tables; its handle goes stale.
  void RemoveMap(enl_channel_map map);

  void Log(enl_log_level level, const char* message) const;
};
