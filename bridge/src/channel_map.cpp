// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "channel_map.h"

namespace enliven::bridge {

void ResolveChannelMap(const RigEntry& rig, enl_rig handle, const int32_t* morph_index,
                       uint32_t morph_count, const int32_t* bone_index, uint32_t bone_count,
                       ChannelMap* out) {
  ChannelMap map(out->morphs.get_allocator().hooks);
  map.rig = handle;
  // A pose's weights start with the rig's morphs in rig order (PoseBuffers::weights), so a
  // rig morph index is its weight index.
  map.morphs.assign(morph_index, morph_index + morph_count);
  map.bones.resize(bone_count);
  map.rest.resize(bone_count);
  const auto bones = rig.rig.bones();
  for (uint32_t j = 0; j < bone_count; ++j) {
    const int32_t b = bone_index[j];
    if (b < 0) {
      map.bones[j] = ChannelMap::kUntouched;
      continue;
    }
    map.bones[j] = ChannelMap::kRest;
    for (size_t k = 0; k < rig.driven_bones.size(); ++k)
      if (rig.driven_bones[k] == b) map.bones[j] = static_cast<int32_t>(k);
    map.rest[j] = bones[static_cast<size_t>(b)].rest;
  }
  *out = std::move(map);
}

bool PoseGatherJob::Validate() const {
  if (!map || !pose) return false;
  for (int32_t m : map->morphs)
    if (m >= static_cast<int32_t>(pose->morph_count())) return false;
  for (int32_t b : map->bones)
    if (b >= static_cast<int32_t>(pose->bone_count())) return false;
  return map->rest.size() == map->bones.size();
}

void PoseGatherJob::Run() const {
  if (weights) {
    const float* from = pose->weights.data();
    const int32_t* index = map->morphs.data();
    for (uint32_t j = 0, n = map->morph_count(); j < n; ++j)
      if (index[j] >= 0) weights[j] = from[index[j]];
  }
  if (!rotations && !translations && !scales) return;
  for (uint32_t j = 0, n = map->bone_count(); j < n; ++j) {
    const int32_t slot = map->bones[j];
    if (slot == ChannelMap::kUntouched) continue;
    // The same transforms as enl_character_get_bone_poses, bit for bit: OFFSET is the
    // pose's offset, LOCAL is ApplyOffset(rest, offset); a rest bone has the identity offset,
    // so its LOCAL is its rest.
    animation::Transform t;
    if (slot >= 0)
      t = local ? animation::ApplyOffset(map->rest[j], pose->offset(static_cast<uint32_t>(slot)))
                : pose->offset(static_cast<uint32_t>(slot));
    else if (local)
      t = map->rest[j];
    if (rotations) {
      float* r = rotations + 4 * static_cast<size_t>(j);
      r[0] = t.rotation.x;
      r[1] = t.rotation.y;
      r[2] = t.rotation.z;
      r[3] = t.rotation.w;
    }
    if (translations) {
      float* p = translations + 3 * static_cast<size_t>(j);
      p[0] = t.translation.x;
      p[1] = t.translation.y;
      p[2] = t.translation.z;
    }
    if (scales) {
      float* s = scales + 3 * static_cast<size_t>(j);
      s[0] = t.scale.x;
      s[1] = t.scale.y;
      s[2] = t.scale.z;
    }
  }
}

}  // namespace enliven::bridge
