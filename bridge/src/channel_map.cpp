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
  const animation::Transform identity;  // a rest bone's offset
  for (uint32_t j = 0, n = map->bone_count(); j < n; ++j) {
    const int32_t slot = map->bones[j];
    if (slot == ChannelMap::kUntouched) continue;
    // The same transforms as enl_character_get_bone_poses, bit for bit: OFFSET is the
    // pose's offset, LOCAL is ApplyOffset(rest, offset); a rest bone has the identity offset,
    // so its LOCAL is its rest. ApplyOffset works part by part, so each part asked for is
    // read alone (the pose keeps its parts apart: reading a part not asked for would pull
    // in its cache lines for nothing).
    const auto s = static_cast<uint32_t>(slot);
    const animation::Transform& rest = map->rest[j];
    if (rotations) {
      const glm::quat q = slot >= 0 ? (local ? glm::normalize(rest.rotation * pose->rotations[s])
                                             : pose->rotations[s])
                                    : (local ? rest.rotation : identity.rotation);
      float* r = rotations + 4 * static_cast<size_t>(j);
      r[0] = q.x;
      r[1] = q.y;
      r[2] = q.z;
      r[3] = q.w;
    }
    if (translations) {
      const glm::vec3 t = slot >= 0 ? (local ? rest.translation + pose->translation(s)
                                             : pose->translation(s))
                                    : (local ? rest.translation : identity.translation);
      float* p = translations + 3 * static_cast<size_t>(j);
      p[0] = t.x;
      p[1] = t.y;
      p[2] = t.z;
    }
    if (scales) {
      const glm::vec3 c = slot >= 0 ? (local ? rest.scale * pose->scale(s) : pose->scale(s))
                                    : (local ? rest.scale : identity.scale);
      float* p = scales + 3 * static_cast<size_t>(j);
      p[0] = c.x;
      p[1] = c.y;
      p[2] = c.z;
    }
  }
}

}  // namespace enliven::bridge
