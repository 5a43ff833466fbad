// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "context.h"

namespace {
constexpr uint32_t kRigSlotBits = 16;
constexpr uint32_t kRigSlotMask = (1u << kRigSlotBits) - 1;
}  // namespace

enl_context::enl_context(const enl_context_desc& desc, uint32_t max_characters)
    : hooks(enliven::bridge::HooksOf(desc.allocator)),
      logger(desc.logger),
      max_rigs(desc.max_rigs),
      rigs(enliven::runtime::HookAllocator<RigSlot>(&hooks)),
      characters(&hooks, max_characters),
      maps(enliven::runtime::HookAllocator<MapSlot>(&hooks)) {
  rigs.reserve(max_rigs);
}

const std::shared_ptr<const enliven::runtime::RigEntry>* enl_context::FindRig(enl_rig rig) const {
  const uint32_t slot_plus_one = rig.id & kRigSlotMask;
  if (slot_plus_one == 0 || slot_plus_one > rigs.size()) return nullptr;
  const RigSlot& s = rigs[slot_plus_one - 1];
  if (!s.rig || s.generation != (rig.id >> kRigSlotBits)) return nullptr;
  return &s.rig;
}

uint32_t enl_context::AddRig(std::shared_ptr<const enliven::runtime::RigEntry> rig) {
  uint32_t slot = 0;
  while (slot < rigs.size() && rigs[slot].rig) ++slot;
  if (slot == rigs.size()) {
    if (rigs.size() >= max_rigs) return 0;
    rigs.push_back(RigSlot{});
  }
  rigs[slot].rig = std::move(rig);
  return (rigs[slot].generation << kRigSlotBits) | (slot + 1);
}

void enl_context::RemoveRig(enl_rig rig) {
  RigSlot& s = rigs[(rig.id & kRigSlotMask) - 1];
  s.rig.reset();
  s.generation = (s.generation + 1) & 0xFFFFu;
}

// Channel-map ids as rig ids: (generation << 16) | (slot + 1).
const enliven::bridge::ChannelMap* enl_context::FindMap(enl_channel_map map) const {
  const uint32_t slot_plus_one = map.id & kRigSlotMask;
  if (slot_plus_one == 0 || slot_plus_one > maps.size()) return nullptr;
  const MapSlot& s = maps[slot_plus_one - 1];
  if (!s.alive || s.generation != (map.id >> kRigSlotBits)) return nullptr;
  return &s.map;
}

uint32_t enl_context::AddMap(enliven::bridge::ChannelMap map) {
  uint32_t slot = 0;
  while (slot < maps.size() && maps[slot].alive) ++slot;
  if (slot == maps.size()) {
    if (maps.size() >= kMaxChannelMaps) return 0;
    maps.push_back(MapSlot{0, false, enliven::bridge::ChannelMap(&hooks)});
  }
  maps[slot].map = std::move(map);
  maps[slot].alive = true;
  return (maps[slot].generation << kRigSlotBits) | (slot + 1);
}

void enl_context::RemoveMap(enl_channel_map map) {
  MapSlot& s = maps[(map.id & kRigSlotMask) - 1];
  s.map = enliven::bridge::ChannelMap(&hooks);  // frees the tables now, not at the next create
  s.alive = false;
  s.generation = (s.generation + 1) & 0xFFFFu;
}

void enl_context::Log(enl_log_level level, const char* message) const {
  if (logger.log) logger.log(level, message, logger.user_data);
}
