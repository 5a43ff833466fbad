// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Version, results and the context.
#include <new>

#include "c_api_checks.h"
#include "enliven/enliven.h"

using enliven::bridge::CheckContext;
using enliven::bridge::CheckDt;
using enliven::bridge::CheckPointer;
using enliven::bridge::Fail;
using enliven::runtime::CharacterPool;
using enliven::runtime::Hooks;

// The C structs are part of the ABI: their layout must not change silently.
static_assert(sizeof(enl_rig) == 4 && sizeof(enl_character) == 4, "handle size");
static_assert(sizeof(enl_bone_pose) == 44, "enl_bone_pose layout");
static_assert(sizeof(enl_character_desc) == 24, "enl_character_desc layout");
static_assert(sizeof(enl_allocator) == 3 * sizeof(void*), "enl_allocator layout");
static_assert(sizeof(enl_gaze_desc) == 17 * 4, "enl_gaze_desc layout");
static_assert(sizeof(enl_gaze_state) == 21 * 4, "enl_gaze_state layout");
static_assert(sizeof(enl_eyelid_state) == 4 * 4, "enl_eyelid_state layout");
static_assert(sizeof(enl_affect) == 16 * 4, "enl_affect layout");
static_assert(sizeof(enl_affect_desc) == 7 * 4, "enl_affect_desc layout");
static_assert(sizeof(enl_profile_error) == 200, "enl_profile_error layout");
static_assert(sizeof(enl_profile) == 4, "enl_profile layout");
static_assert(sizeof(enl_mapping_error) == 200, "enl_mapping_error layout");
static_assert(sizeof(enl_rig_desc) == 4 * sizeof(void*), "enl_rig_desc layout");
static_assert(sizeof(enl_rig_info) == 12 * 4, "enl_rig_info layout");
static_assert(sizeof(enl_binding_entry) == 5 * sizeof(void*), "enl_binding_entry layout");
static_assert(sizeof(enl_rig_bone) == 2 * sizeof(void*) + 12 * 4, "enl_rig_bone layout");

extern "C" {

uint32_t enl_version(void) { return ENL_VERSION; }

const char* enl_version_string(void) {
#define ENL_STR2(x) #x
#define ENL_STR(x) ENL_STR2(x)
  return ENL_STR(ENL_VERSION_MAJOR) "." ENL_STR(ENL_VERSION_MINOR) "." ENL_STR(ENL_VERSION_PATCH);
#undef ENL_STR
#undef ENL_STR2
}

const char* enl_result_string(int32_t result) {
  switch (result) {
    case ENL_OK: return "ok";
    case ENL_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case ENL_ERROR_INVALID_HANDLE: return "invalid handle";
    case ENL_ERROR_BUFFER_TOO_SMALL: return "buffer too small";
    case ENL_ERROR_OUT_OF_MEMORY: return "out of memory";
    case ENL_ERROR_CAPACITY: return "capacity reached";
    case ENL_ERROR_IO: return "i/o error";
    case ENL_ERROR_INVALID_DATA: return "invalid data";
    case ENL_ERROR_UNSUPPORTED: return "unsupported";
    case ENL_RESULT_COUNT_: break;
  }
  return "unknown result";
}

enl_result enl_context_create(const enl_context_desc* desc, enl_context** out_context) {
  // No context yet: a failure goes to the desc's logger, if it has one.
  const enl_result result = enliven::bridge::Guarded("enl_context_create", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_create";
    ENL_TRY(CheckPointer(out_context, "out_context", fn));
    enl_context_desc d{};
    if (desc) d = *desc;
    if ((d.allocator.alloc == nullptr) != (d.allocator.free == nullptr))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: set both allocator functions or neither", fn);
    if (d.max_characters == 0) d.max_characters = 1024;
    if (d.max_rigs == 0) d.max_rigs = 64;
    if (d.max_characters > CharacterPool::kMaxCapacity)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: max_characters %u is over %u", fn,
                  d.max_characters, CharacterPool::kMaxCapacity);
    if (d.max_rigs > 65535)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: max_rigs %u is over 65535", fn, d.max_rigs);
    const Hooks hooks = enliven::bridge::HooksOf(d.allocator);
    void* memory = hooks.Alloc(sizeof(enl_context));
    if (!memory) return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: allocator returned NULL", fn);
    try {
      *out_context = new (memory) enl_context(d, d.max_characters);
    } catch (const std::bad_alloc&) {
      hooks.Free(memory);
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory reserving %u characters", fn,
                  d.max_characters);
    }
    return ENL_OK;
  });
  if (result != ENL_OK && desc && desc->logger.log)
    desc->logger.log(ENL_LOG_ERROR, enl_last_error(), desc->logger.user_data);
  return result;
}

void enl_context_destroy(enl_context* context) {
  if (!context) return;
  const Hooks hooks = context->hooks;
  context->~enl_context();
  hooks.Free(context);
}

enl_result enl_context_get_character_count(const enl_context* context, uint32_t* out_count) {
  return enliven::bridge::Guarded(context, "enl_context_get_character_count", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_get_character_count";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_count, "out_count", fn));
    *out_count = context->characters.size();
    return ENL_OK;
  });
}

enl_result enl_context_update(enl_context* context, float dt) {
  return enliven::bridge::Guarded("enl_context_update", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_update";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckDt(dt, fn));
    if (!context->characters.Update(0, context->characters.size(), dt))
      return Fail(ENL_ERROR_CAPACITY, "%s: too many updates of this context run at once", fn);
    return ENL_OK;
  });
}

enl_result enl_context_update_range(enl_context* context, uint32_t first, uint32_t count,
                                    float dt) {
  return enliven::bridge::Guarded("enl_context_update_range", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_update_range";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckDt(dt, fn));
    const uint32_t size = context->characters.size();
    if (first > size || count > size - first)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: range [%u, %u + %u) is past the %u characters",
                  fn, first, first, count, size);
    if (!context->characters.Update(first, count, dt))
      return Fail(ENL_ERROR_CAPACITY, "%s: more than %u updates of this context run at once", fn,
                  CharacterPool::kMaxConcurrentUpdates);
    return ENL_OK;
  });
}

}  // extern "C"
