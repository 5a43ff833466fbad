// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "character_pool.h"
#include "enliven/enliven.h"
#include "hook_allocator.h"

/// The C API's context: allocator and logger hooks, the rig table, the characters.
struct enl_context {
  enliven::bridge::Hooks hooks;
  enl_logger logger{};
  uint32_t max_rigs = 0;

  struct RigSlot {
    uint32_t generation = 0;
    std::shared_ptr<const enliven::bridge::RigEntry> rig;  // null: free
  };
  std::vector<RigSlot, enliven::bridge::HookAllocator<RigSlot>> rigs;
  enliven::bridge::CharacterPool characters;

  enl_context(const enl_context_desc& desc, uint32_t max_characters);

  /// The rig behind a handle, or null.
  const std::shared_ptr<const enliven::bridge::RigEntry>* FindRig(enl_rig rig) const;
  /// Stores a rig; returns its handle id, 0 when the table is full.
  uint32_t AddRig(std::shared_ptr<const enliven::bridge::RigEntry> rig);
  void RemoveRig(enl_rig rig);

  void Log(enl_log_level level, const char* message) const;
};
