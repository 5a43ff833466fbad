// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Bulk I/O for engines: channel maps, many poses read in one call, many inputs set in one.
#include <cstdio>
#include <memory>

#include "c_api_checks.h"
#include "c_api_inputs.h"
#include "channel_map.h"

using enliven::bridge::ChannelMap;
using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::CheckRange;
using enliven::bridge::Fail;
using enliven::bridge::Finite;
using enliven::bridge::InRange;
using enliven::bridge::kStateCount;
using enliven::bridge::kStateLimits;
using enliven::runtime::CharacterPool;
namespace bridge = enliven::bridge;

static_assert(sizeof(enl_channel_map) == 4, "enl_channel_map layout");
static_assert(sizeof(enl_channel_map_desc) == (sizeof(void*) == 8 ? 40 : 20),
              "enl_channel_map_desc layout");
static_assert(sizeof(enl_pose_read) == (sizeof(void*) == 8 ? 104 : 56), "enl_pose_read layout");
static_assert(sizeof(enl_character_input) == 20 * 4, "enl_character_input layout");
static_assert(ENL_INPUT_STATE_BIT(ENL_STATE_DOMINANCE) == (ENL_INPUT_STATES + 1u) >> 1,
              "ENL_INPUT_STATES holds the five state bits");

namespace {

constexpr uint32_t kKnownInputFlags = ENL_INPUT_STATES | ENL_INPUT_EMOTIONS | ENL_INPUT_TARGET |
                                      ENL_INPUT_CLEAR_TARGET | ENL_INPUT_CONVERSATION |
                                      ENL_INPUT_LOD;

// Each index -1 or below `limit`; the message names the entry ("desc->bones[3]").
// `what` is the array ("bones"), `count_name` its count ("bone_count").
enl_result CheckIndices(const int32_t* index, uint32_t count, uint32_t limit, const char* what,
                        const char* count_name, const char* fn) {
  if (count > ChannelMap::kMaxSlots)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: desc->%s %u is over %u", fn, count_name, count,
                ChannelMap::kMaxSlots);
  if (count > 0 && !index)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: desc->%s is NULL with desc->%s %u", fn, what,
                count_name, count);
  for (uint32_t k = 0; k < count; ++k)
    if (index[k] < -1 || (index[k] >= 0 && static_cast<uint32_t>(index[k]) >= limit))
      return Fail(ENL_ERROR_INVALID_ARGUMENT,
                  "%s: desc->%s[%u] %d is neither -1 nor below the rig's %u %s", fn, what, k,
                  static_cast<int>(index[k]), limit, what);
  return ENL_OK;
}

// A row array given (non-null) needs a stride of at least its row's floats.
enl_result CheckStride(const float* rows, uint32_t stride, uint64_t row, const char* what,
                       const char* fn) {
  if (rows && stride < row)
    return Fail(ENL_ERROR_BUFFER_TOO_SMALL, "%s: %s_stride %u is below the row's %llu floats", fn,
                what, stride, static_cast<unsigned long long>(row));
  return ENL_OK;
}

float* Row(float* rows, uint32_t stride, uint32_t k) {
  return rows ? rows + static_cast<size_t>(k) * stride : nullptr;
}

// One entry of a bulk set, checked; names the entry and field when it fails.
enl_result CheckInput(const enl_context* context, const enl_character_input& in, uint32_t k,
                      const char* fn) {
  if (context->characters.Resolve(in.character.id) == CharacterPool::kInvalid)
    return Fail(ENL_ERROR_INVALID_HANDLE, "%s: inputs[%u].character (0x%08x) is not alive", fn, k,
                in.character.id);
  const uint32_t flags = in.flags;
  if (flags & ~kKnownInputFlags)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: inputs[%u].flags 0x%x has unknown bits 0x%x", fn,
                k, flags, flags & ~kKnownInputFlags);
  if ((flags & ENL_INPUT_TARGET) && (flags & ENL_INPUT_CLEAR_TARGET))
    return Fail(ENL_ERROR_INVALID_ARGUMENT,
                "%s: inputs[%u].flags sets both ENL_INPUT_TARGET and ENL_INPUT_CLEAR_TARGET", fn,
                k);
  // The labels are formatted only for a value that fails: the checks run on every field of
  // every entry, the messages almost never.
  char what[64];
  for (int32_t s = 0; s < kStateCount; ++s) {
    const bridge::StateLimits& limits = kStateLimits[s];
    if ((flags & ENL_INPUT_STATE_BIT(s)) && !InRange(in.state[s], limits.lo, limits.hi)) {
      std::snprintf(what, sizeof what, "inputs[%u].state[%d] (%s)", k, static_cast<int>(s),
                    limits.name);
      return CheckRange(in.state[s], limits.lo, limits.hi, what, fn);
    }
  }
  if (flags & ENL_INPUT_EMOTIONS)
    for (int32_t e = 0; e < ENL_EMOTION_COUNT; ++e)
      if (!InRange(in.emotion[e], bridge::kIntensityMin, bridge::kIntensityMax)) {
        std::snprintf(what, sizeof what, "inputs[%u].emotion[%d] (%s)", k, static_cast<int>(e),
                      enl_emotion_name(e));
        return CheckRange(in.emotion[e], bridge::kIntensityMin, bridge::kIntensityMax, what, fn);
      }
  if ((flags & ENL_INPUT_TARGET) && !Finite(in.target, 3)) {
    std::snprintf(what, sizeof what, "inputs[%u].target", k);
    return bridge::FailNotFinite(what, fn);
  }
  if ((flags & ENL_INPUT_CONVERSATION) && !bridge::IsConversationMode(in.conversation_mode)) {
    std::snprintf(what, sizeof what, "inputs[%u].conversation_mode", k);
    return bridge::FailConversationMode(in.conversation_mode, what, fn);
  }
  if ((flags & ENL_INPUT_LOD) && !bridge::IsLod(in.lod)) {
    std::snprintf(what, sizeof what, "inputs[%u].lod", k);
    return bridge::FailLod(in.lod, what, fn);
  }
  return ENL_OK;
}

void ApplyInput(CharacterPool& pool, const enl_character_input& in) {
  const uint32_t i = pool.Resolve(in.character.id);
  const uint32_t flags = in.flags;
  for (int32_t s = 0; s < kStateCount; ++s)
    if (flags & ENL_INPUT_STATE_BIT(s)) bridge::ApplyState(pool, i, s, in.state[s]);
  if (flags & ENL_INPUT_EMOTIONS)
    for (int32_t e = 0; e < ENL_EMOTION_COUNT; ++e) bridge::ApplyEmotion(pool, i, e, in.emotion[e]);
  if (flags & ENL_INPUT_TARGET) bridge::ApplyAttentionTarget(pool, i, in.target);
  if (flags & ENL_INPUT_CLEAR_TARGET) bridge::ClearAttentionTarget(pool, i);
  if (flags & ENL_INPUT_CONVERSATION) bridge::ApplyConversationMode(pool, i, in.conversation_mode);
  if (flags & ENL_INPUT_LOD) bridge::ApplyLod(pool, i, in.lod);
}

}  // namespace

extern "C" {

enl_result enl_channel_map_create(enl_context* context, const enl_channel_map_desc* desc,
                                  enl_channel_map* out_map) {
  return bridge::Guarded(context, "enl_channel_map_create", [&]() -> enl_result {
    constexpr const char* fn = "enl_channel_map_create";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(desc, "desc", fn));
    ENL_TRY(CheckPointer(out_map, "out_map", fn));
    const auto* rig = context->FindRig(desc->rig);
    if (!rig)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: desc->rig 0x%08x is not alive", fn, desc->rig.id);
    const auto& entry = **rig;
    ENL_TRY(CheckIndices(desc->morphs, desc->morph_count,
                         static_cast<uint32_t>(entry.rig.morph_names().size()), "morphs",
                         "morph_count", fn));
    ENL_TRY(CheckIndices(desc->bones, desc->bone_count,
                         static_cast<uint32_t>(entry.rig.bones().size()), "bones", "bone_count",
                         fn));
    ChannelMap map(&context->hooks);
    bridge::ResolveChannelMap(entry, desc->rig, desc->morphs, desc->morph_count, desc->bones,
                              desc->bone_count, &map);
    const uint32_t id = context->AddMap(std::move(map));
    if (id == 0)
      return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds %u channel maps", fn,
                  enl_context::kMaxChannelMaps);
    out_map->id = id;
    return ENL_OK;
  });
}

enl_result enl_channel_map_destroy(enl_context* context, enl_channel_map map) {
  return bridge::Guarded(context, "enl_channel_map_destroy", [&]() -> enl_result {
    constexpr const char* fn = "enl_channel_map_destroy";
    ENL_TRY(CheckContext(context, fn));
    if (!context->FindMap(map))
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: channel map handle 0x%08x is not alive", fn,
                  map.id);
    context->RemoveMap(map);
    return ENL_OK;
  });
}

enl_result enl_read_poses(const enl_context* context, const enl_pose_read* read) {
  return bridge::Guarded(context, "enl_read_poses", [&]() -> enl_result {
    constexpr const char* fn = "enl_read_poses";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(read, "read", fn));
    const ChannelMap* map = context->FindMap(read->map);
    if (!map)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: channel map handle 0x%08x is not alive", fn,
                  read->map.id);
    const auto* rig = context->FindRig(map->rig);
    if (!rig)
      return Fail(ENL_ERROR_INVALID_HANDLE,
                  "%s: the rig 0x%08x of channel map 0x%08x was destroyed (the map is stale)", fn,
                  map->rig.id, read->map.id);
    if (read->space != ENL_BONE_SPACE_LOCAL && read->space != ENL_BONE_SPACE_OFFSET)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown bone space %d", fn,
                  static_cast<int>(read->space));
    const uint64_t bones = map->bone_count();
    ENL_TRY(CheckStride(read->weights, read->weight_stride, map->morph_count(), "weight", fn));
    ENL_TRY(CheckStride(read->rotations, read->rotation_stride, 4 * bones, "rotation", fn));
    ENL_TRY(
        CheckStride(read->translations, read->translation_stride, 3 * bones, "translation", fn));
    ENL_TRY(CheckStride(read->scales, read->scale_stride, 3 * bones, "scale", fn));
    if (read->count == 0) return ENL_OK;
    ENL_TRY(CheckPointer(read->characters, "read->characters", fn));
    const CharacterPool& pool = context->characters;
    const enliven::runtime::RigEntry* on = rig->get();
    for (uint32_t k = 0; k < read->count; ++k) {
      const uint32_t i = pool.Resolve(read->characters[k].id);
      if (i == CharacterPool::kInvalid)
        return Fail(ENL_ERROR_INVALID_HANDLE, "%s: characters[%u] (0x%08x) is not alive", fn, k,
                    read->characters[k].id);
      if (pool.pose(i).rig.get() != on)
        return Fail(ENL_ERROR_INVALID_ARGUMENT,
                    "%s: characters[%u] (0x%08x) is not on the map's rig 0x%08x", fn, k,
                    read->characters[k].id, map->rig.id);
    }
    // Checked: from here nothing fails. Resolving again costs two loads per character and
    // keeps the call free of a scratch array.
    for (uint32_t k = 0; k < read->count; ++k) {
      const uint32_t i = pool.Resolve(read->characters[k].id);
      const uint32_t serial = pool.pose_serial(i);
      const bool write = !read->serials || read->serials[k] != serial;
      if (read->dirty) read->dirty[k] = write ? 1 : 0;
      if (!write) continue;
      bridge::PoseGatherJob job;
      job.map = map;
      job.pose = &pool.pose(i);
      job.local = read->space == ENL_BONE_SPACE_LOCAL;
      job.weights = Row(read->weights, read->weight_stride, k);
      job.rotations = Row(read->rotations, read->rotation_stride, k);
      job.translations = Row(read->translations, read->translation_stride, k);
      job.scales = Row(read->scales, read->scale_stride, k);
      job.Run();
      if (read->serials) read->serials[k] = serial;
    }
    return ENL_OK;
  });
}

enl_result enl_set_character_inputs(enl_context* context, const enl_character_input* inputs,
                                    uint32_t count) {
  return bridge::Guarded(context, "enl_set_character_inputs", [&]() -> enl_result {
    constexpr const char* fn = "enl_set_character_inputs";
    ENL_TRY(CheckContext(context, fn));
    if (count == 0) return ENL_OK;
    ENL_TRY(CheckPointer(inputs, "inputs", fn));
    for (uint32_t k = 0; k < count; ++k) ENL_TRY(CheckInput(context, inputs[k], k, fn));
    for (uint32_t k = 0; k < count; ++k) ApplyInput(context->characters, inputs[k]);
    return ENL_OK;
  });
}

}  // extern "C"
