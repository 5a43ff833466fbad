// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Characters: create, update, read the pose, blink and AI-state calls.
#include <algorithm>
#include <cmath>
#include <new>

#include "c_api_checks.h"
#include "c_api_inputs.h"

using enliven::bridge::CheckContext;
using enliven::bridge::CheckDt;
using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;
using enliven::bridge::ResolveCharacter;
using enliven::runtime::CharacterPool;
using enliven::runtime::CharacterSetup;

namespace {

enl_result CheckRate(float rate, const char* fn) {
  if (!std::isfinite(rate) || rate < 0.0f || rate > 60.0f)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: blink rate %g is not in [0, 60] per minute",
                fn, static_cast<double>(rate));
  return ENL_OK;
}

void WritePose(const enliven::animation::Transform& t, uint32_t bone, enl_bone_pose* out) {
  out->bone_index = bone;
  out->translation[0] = t.translation.x;
  out->translation[1] = t.translation.y;
  out->translation[2] = t.translation.z;
  out->rotation[0] = t.rotation.x;
  out->rotation[1] = t.rotation.y;
  out->rotation[2] = t.rotation.z;
  out->rotation[3] = t.rotation.w;
  out->scale[0] = t.scale.x;
  out->scale[1] = t.scale.y;
  out->scale[2] = t.scale.z;
}

}  // namespace

extern "C" {

enl_result enl_character_create(enl_context* context, const enl_character_desc* desc,
                                enl_character* out_character) {
  return enliven::bridge::Guarded(context, "enl_character_create", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_create";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(desc, "desc", fn));
    ENL_TRY(CheckPointer(out_character, "out_character", fn));
    const auto* rig = context->FindRig(desc->rig);
    if (!rig) return Fail(ENL_ERROR_INVALID_HANDLE, "%s: desc->rig 0x%08x is not alive", fn, desc->rig.id);
    ENL_TRY(CheckRate(desc->blink_rate_per_min, fn));
    if (context->characters.size() >= context->characters.capacity())
      return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds max_characters = %u", fn,
                  context->characters.capacity());
    CharacterSetup setup;
    setup.rig = *rig;
    setup.seed = desc->seed;
    if (desc->blink_rate_per_min > 0.0f) setup.blink_rate_per_min = desc->blink_rate_per_min;
    try {
      const uint32_t id = context->characters.Create(setup);
      if (id == 0) return Fail(ENL_ERROR_CAPACITY, "%s: no free character slot", fn);
      out_character->id = id;
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory for the pose buffers", fn);
    }
    return ENL_OK;
  });
}

enl_result enl_character_destroy(enl_context* context, enl_character character) {
  return enliven::bridge::Guarded(context, "enl_character_destroy", [&]() -> enl_result {
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, "enl_character_destroy", &i));
    context->characters.Destroy(i);
    return ENL_OK;
  });
}

enl_result enl_character_update(enl_context* context, enl_character character, float dt) {
  return enliven::bridge::Guarded("enl_character_update", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_update";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckDt(dt, fn));
    if (!context->characters.Update(i, 1, dt))
      return Fail(ENL_ERROR_CAPACITY, "%s: too many updates of this context run at once", fn);
    return ENL_OK;
  });
}

enl_result enl_update_characters(enl_context* context, const enl_character* characters,
                                 uint32_t count, float dt) {
  return enliven::bridge::Guarded("enl_update_characters", [&]() -> enl_result {
    constexpr const char* fn = "enl_update_characters";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckDt(dt, fn));
    if (count == 0) return ENL_OK;
    ENL_TRY(CheckPointer(characters, "characters", fn));
    for (uint32_t k = 0; k < count; ++k)
      if (context->characters.Resolve(characters[k].id) == CharacterPool::kInvalid)
        return Fail(ENL_ERROR_INVALID_HANDLE, "%s: characters[%u] (0x%08x) is not alive", fn, k,
                    characters[k].id);
    // One update slot for the whole list, taken before any character changes: a full
    // context fails the call with nothing updated, as the header promises.
    CharacterPool& pool = context->characters;
    if (!pool.UpdateEach(count, [&](uint32_t k) { return pool.Resolve(characters[k].id); }, dt))
      return Fail(ENL_ERROR_CAPACITY, "%s: too many updates of this context run at once", fn);
    return ENL_OK;
  });
}

enl_result enl_character_set_lod(enl_context* context, enl_character character, int32_t lod) {
  return enliven::bridge::Guarded(context, "enl_character_set_lod", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_lod";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (!enliven::bridge::IsLod(lod)) return enliven::bridge::FailLod(lod, "lod", fn);
    enliven::bridge::ApplyLod(context->characters, i, lod);
    return ENL_OK;
  });
}

enl_result enl_character_get_morph_count(const enl_context* context, enl_character character,
                                         uint32_t* out_count) {
  return enliven::bridge::Guarded(context, "enl_character_get_morph_count", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_morph_count";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_count, "out_count", fn));
    *out_count = context->characters.pose(i).morph_count();
    return ENL_OK;
  });
}

enl_result enl_character_get_morph_name(const enl_context* context, enl_character character,
                                        uint32_t index, const char** out_name) {
  return enliven::bridge::Guarded(context, "enl_character_get_morph_name", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_morph_name";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_name, "out_name", fn));
    const auto names = context->characters.pose(i).rig->rig.morph_names();
    if (index >= names.size())
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: index %u is not below the %zu morphs", fn,
                  index, names.size());
    *out_name = names[index].c_str();
    return ENL_OK;
  });
}

enl_result enl_character_get_morph_weights(const enl_context* context, enl_character character,
                                           float* out_weights, uint32_t capacity) {
  return enliven::bridge::Guarded(context, "enl_character_get_morph_weights", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_morph_weights";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    const auto& pose = context->characters.pose(i);
    const uint32_t n = pose.morph_count();
    if (n == 0) return ENL_OK;
    ENL_TRY(CheckPointer(out_weights, "out_weights", fn));
    if (capacity < n)
      return Fail(ENL_ERROR_BUFFER_TOO_SMALL, "%s: capacity %u is below the %u morph weights", fn,
                  capacity, n);
    std::copy_n(pose.weights.data(), n, out_weights);
    return ENL_OK;
  });
}

enl_result enl_character_get_bone_count(const enl_context* context, enl_character character,
                                        uint32_t* out_count) {
  return enliven::bridge::Guarded(context, "enl_character_get_bone_count", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_bone_count";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_count, "out_count", fn));
    *out_count = context->characters.pose(i).bone_count();
    return ENL_OK;
  });
}

enl_result enl_character_get_bone_name(const enl_context* context, enl_character character,
                                       uint32_t index, const char** out_name) {
  return enliven::bridge::Guarded(context, "enl_character_get_bone_name", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_bone_name";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_name, "out_name", fn));
    const auto& rig = *context->characters.pose(i).rig;
    if (index >= rig.driven_bones.size())
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: index %u is not below the %zu driven bones", fn,
                  index, rig.driven_bones.size());
    *out_name = rig.rig.bones()[rig.driven_bones[index]].name.c_str();
    return ENL_OK;
  });
}

enl_result enl_character_get_bone_poses(const enl_context* context, enl_character character,
                                        int32_t space, enl_bone_pose* out_poses,
                                        uint32_t capacity) {
  return enliven::bridge::Guarded(context, "enl_character_get_bone_poses", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_bone_poses";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (space != ENL_BONE_SPACE_LOCAL && space != ENL_BONE_SPACE_OFFSET)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown bone space %d", fn,
                  static_cast<int>(space));
    const auto& pose = context->characters.pose(i);
    const auto& rig = *pose.rig;
    const uint32_t n = pose.bone_count();
    if (n == 0) return ENL_OK;
    ENL_TRY(CheckPointer(out_poses, "out_poses", fn));
    if (capacity < n)
      return Fail(ENL_ERROR_BUFFER_TOO_SMALL, "%s: capacity %u is below the %u driven bones", fn,
                  capacity, n);
    for (uint32_t b = 0; b < n; ++b) {
      const auto bone = static_cast<uint32_t>(rig.driven_bones[b]);
      const enliven::animation::Transform offset = pose.offset(b);
      if (space == ENL_BONE_SPACE_OFFSET) {
        WritePose(offset, bone, &out_poses[b]);
      } else {
        WritePose(enliven::animation::ApplyOffset(rig.rig.bones()[bone].rest, offset), bone,
                  &out_poses[b]);
      }
    }
    return ENL_OK;
  });
}

enl_result enl_character_get_time(const enl_context* context, enl_character character,
                                  double* out_seconds) {
  return enliven::bridge::Guarded(context, "enl_character_get_time", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_time";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_seconds, "out_seconds", fn));
    *out_seconds = context->characters.time(i);
    return ENL_OK;
  });
}

enl_result enl_character_request_blink(enl_context* context, enl_character character) {
  return enliven::bridge::Guarded(context, "enl_character_request_blink", [&]() -> enl_result {
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, "enl_character_request_blink", &i));
    enliven::animation::RequestBlink(context->characters.blink(i));
    return ENL_OK;
  });
}

enl_result enl_character_request_wink(enl_context* context, enl_character character, int32_t eye,
                                      float hold_seconds) {
  return enliven::bridge::Guarded(context, "enl_character_request_wink", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_request_wink";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (eye != ENL_EYE_LEFT && eye != ENL_EYE_RIGHT)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown eye %d", fn, static_cast<int>(eye));
    if (!std::isfinite(hold_seconds) || hold_seconds < 0.0f || hold_seconds > 60.0f)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: hold_seconds %g is not in [0, 60]", fn,
                  static_cast<double>(hold_seconds));
    enliven::animation::RequestWink(context->characters.blink(i),
                                    context->characters.blink_params(),
                                    static_cast<enliven::animation::Eye>(eye), hold_seconds);
    return ENL_OK;
  });
}

enl_result enl_character_set_blink_rate(enl_context* context, enl_character character,
                                        float blinks_per_minute) {
  return enliven::bridge::Guarded(context, "enl_character_set_blink_rate", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_blink_rate";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckRate(blinks_per_minute, fn));
    context->characters.base(i).blink_rate_per_min = blinks_per_minute;
    return ENL_OK;
  });
}

enl_result enl_character_set_conversation_mode(enl_context* context, enl_character character,
                                               int32_t mode) {
  return enliven::bridge::Guarded(context, "enl_character_set_conversation_mode", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_conversation_mode";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (!enliven::bridge::IsConversationMode(mode))
      return enliven::bridge::FailConversationMode(mode, "mode", fn);
    enliven::bridge::ApplyConversationMode(context->characters, i, mode);
    return ENL_OK;
  });
}

}  // extern "C"
