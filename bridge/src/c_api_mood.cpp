// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Affect (fatigue, pain, mood, emotions) and the profiles that map it onto the character.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <memory>
#include <new>
#include <string>

#include "c_api_checks.h"
#include "c_api_inputs.h"
#include "enliven/mood/affect.h"
#include "enliven/mood/profile.h"

using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::CheckRange;
using enliven::bridge::Fail;
using enliven::bridge::ResolveCharacter;
using enliven::bridge::kIntensityMax;
using enliven::bridge::kIntensityMin;
namespace mood = enliven::mood;

static_assert(ENL_EMOTION_COUNT == mood::kEmotionCount, "enl_emotion follows mood::Emotion");
static_assert(ENL_EMOTION_JOY == static_cast<int>(mood::Emotion::kJoy) &&
                  ENL_EMOTION_RELIEF == static_cast<int>(mood::Emotion::kRelief),
              "enl_emotion follows mood::Emotion");

namespace {

template <typename S>
void CopyAffect(const S& s, enl_affect* out) {
  out->fatigue = s.fatigue;
  out->pain = s.pain;
  out->pleasure = s.pleasure;
  out->arousal = s.arousal;
  out->dominance = s.dominance;
  for (int e = 0; e < mood::kEmotionCount; ++e) out->emotion[e] = s.emotion[e];
}

// Writes a refused profile's position and sets the last error; INVALID_DATA.
enl_result ProfileFailure(const mood::ProfileError& error, enl_profile_error* out,
                          const char* fn) {
  if (out) {
    out->line = error.line;
    out->column = error.column;
    std::strncpy(out->key, error.key.c_str(), sizeof(out->key) - 1);
    out->key[sizeof(out->key) - 1] = '\0';
  }
  return Fail(ENL_ERROR_INVALID_DATA, "%s: %s", fn, mood::FormatProfileError(error).c_str());
}

// Loads JSON text or a file into a new profile object, or says why not.
enl_result Load(const char* json, const char* path, const char* name, enl_profile_error* out_error,
                const char* fn, std::shared_ptr<const mood::Profile>* out) {
  if (out_error) *out_error = enl_profile_error{};
  if (path && !std::ifstream(path, std::ios::binary))
    return Fail(ENL_ERROR_IO, "%s: cannot open '%s'", fn, path);
  auto profile = std::make_shared<mood::Profile>();
  mood::ProfileError error;
  const bool ok = path ? mood::LoadProfileFromFile(path, profile.get(), &error)
                       : mood::LoadProfileFromJson(json, name ? name : "profile", profile.get(),
                                                   &error);
  if (!ok) return ProfileFailure(error, out_error, fn);
  *out = std::move(profile);
  return ENL_OK;
}

enl_result ResolveProfile(const enl_context* context, enl_profile profile, const char* fn,
                          int32_t* slot) {
  *slot = context->characters.mood().profiles().Slot(profile.id);
  if (*slot < 0)
    return Fail(ENL_ERROR_INVALID_HANDLE, "%s: profile handle 0x%08x is not alive", fn,
                profile.id);
  return ENL_OK;
}

enl_result Create(enl_context* context, const char* json, const char* path, const char* name,
                  enl_profile* out_profile, enl_profile_error* out_error, const char* fn) {
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(path ? path : json, path ? "path" : "json", fn));
  ENL_TRY(CheckPointer(out_profile, "out_profile", fn));
  try {
    std::shared_ptr<const mood::Profile> profile;
    ENL_TRY(Load(json, path, name, out_error, fn, &profile));
    const uint32_t id = context->characters.mood().profiles().Add(std::move(profile));
    if (id == 0)
      return Fail(ENL_ERROR_CAPACITY, "%s: the context already holds %u profiles", fn,
                  enliven::runtime::ProfileTable::kMaxProfiles - 1);
    out_profile->id = id;
    return ENL_OK;
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
  }
}

enl_result Reload(enl_context* context, enl_profile profile, const char* json, const char* path,
                  const char* name, enl_profile_error* out_error, const char* fn) {
  ENL_TRY(CheckContext(context, fn));
  ENL_TRY(CheckPointer(path ? path : json, path ? "path" : "json", fn));
  int32_t slot;
  ENL_TRY(ResolveProfile(context, profile, fn, &slot));
  if (slot == 0)
    return Fail(ENL_ERROR_INVALID_HANDLE,
                "%s: the built-in profile cannot be replaced; create one of your own", fn);
  try {
    std::shared_ptr<const mood::Profile> loaded;
    ENL_TRY(Load(json, path, name, out_error, fn, &loaded));
    context->characters.mood().profiles().Replace(slot, std::move(loaded));
    return ENL_OK;
  } catch (const std::bad_alloc&) {
    return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
  }
}

}  // namespace

extern "C" {

const char* enl_emotion_name(int32_t emotion) {
  if (emotion < ENL_EMOTION_JOY || emotion >= ENL_EMOTION_COUNT) return nullptr;
  return mood::EmotionName(static_cast<mood::Emotion>(emotion));
}

enl_result enl_character_set_state(enl_context* context, enl_character character,
                                   int32_t state, float value) {
  return enliven::bridge::Guarded(context, "enl_character_set_state", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_state";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (!enliven::bridge::IsState(state))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown state %d", fn, static_cast<int>(state));
    const enliven::bridge::StateLimits& limits = enliven::bridge::kStateLimits[state];
    ENL_TRY(CheckRange(value, limits.lo, limits.hi, limits.name, fn));
    enliven::bridge::ApplyState(context->characters, i, state, value);
    return ENL_OK;
  });
}

enl_result enl_character_set_emotion(enl_context* context, enl_character character,
                                     int32_t emotion, float intensity) {
  return enliven::bridge::Guarded(context, "enl_character_set_emotion", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_emotion";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (emotion < ENL_EMOTION_JOY || emotion >= ENL_EMOTION_COUNT)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown emotion %d", fn,
                  static_cast<int>(emotion));
    ENL_TRY(CheckRange(intensity, kIntensityMin, kIntensityMax, "intensity", fn));
    enliven::bridge::ApplyEmotion(context->characters, i, emotion, intensity);
    return ENL_OK;
  });
}

enl_result enl_character_set_emotion_by_name(enl_context* context, enl_character character,
                                             const char* name, float intensity) {
  return enliven::bridge::Guarded(context, "enl_character_set_emotion_by_name", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_emotion_by_name";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(name, "name", fn));
    mood::Emotion e;
    if (!mood::EmotionFromName(name, &e))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown emotion '%s'", fn, name);
    ENL_TRY(CheckRange(intensity, kIntensityMin, kIntensityMax, "intensity", fn));
    enliven::bridge::ApplyEmotion(context->characters, i, static_cast<int32_t>(e), intensity);
    return ENL_OK;
  });
}

enl_result enl_character_get_affect(const enl_context* context, enl_character character,
                                    enl_affect* out_current, enl_affect* out_targets) {
  return enliven::bridge::Guarded(context, "enl_character_get_affect", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_affect";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (!out_current && !out_targets)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: both outputs are NULL", fn);
    const auto& stage = context->characters.mood();
    if (out_current) {
      const mood::AffectState& s = stage.state(i);
      CopyAffect(s, out_current);
      out_current->effective_pleasure = s.effective_pleasure;
      out_current->effective_arousal = s.effective_arousal;
      out_current->effective_dominance = s.effective_dominance;
    }
    if (out_targets) {
      const mood::AffectTargets& t = stage.targets(i);
      CopyAffect(t, out_targets);
      // What the state would reach: the same formula on the targets.
      const mood::AffectState reached = mood::MakeAffectState(t);
      out_targets->effective_pleasure = reached.effective_pleasure;
      out_targets->effective_arousal = reached.effective_arousal;
      out_targets->effective_dominance = reached.effective_dominance;
    }
    return ENL_OK;
  });
}

enl_result enl_context_set_affect_desc(enl_context* context, const enl_affect_desc* desc) {
  return enliven::bridge::Guarded(context, "enl_context_set_affect_desc", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_set_affect_desc";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(desc, "desc", fn));
    const std::pair<const char*, float> fields[] = {
        {"emotion_rise_s", desc->emotion_rise_s}, {"emotion_decay_s", desc->emotion_decay_s},
        {"mood_s", desc->mood_s},                 {"pain_rise_s", desc->pain_rise_s},
        {"pain_fall_s", desc->pain_fall_s},       {"fatigue_rise_s", desc->fatigue_rise_s},
        {"fatigue_fall_s", desc->fatigue_fall_s}};
    for (const auto& [name, value] : fields) ENL_TRY(CheckRange(value, 0.01f, 3600.0f, name, fn));
    mood::AffectParams p;
    p.emotion_rise_s = desc->emotion_rise_s;
    p.emotion_decay_s = desc->emotion_decay_s;
    p.mood_s = desc->mood_s;
    p.pain_rise_s = desc->pain_rise_s;
    p.pain_fall_s = desc->pain_fall_s;
    p.fatigue_rise_s = desc->fatigue_rise_s;
    p.fatigue_fall_s = desc->fatigue_fall_s;
    // The speed caps keep their default relation to the time constants (affect.h).
    p.emotion_max_speed = 1.2f / std::min(p.emotion_rise_s, p.emotion_decay_s);
    p.mood_max_speed = 1.2f * 2.0f / p.mood_s;
    p.pain_max_speed = 1.2f / std::min(p.pain_rise_s, p.pain_fall_s);
    p.fatigue_max_speed = 1.2f / std::min(p.fatigue_rise_s, p.fatigue_fall_s);
    if (!p.Validate()) return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: inconsistent desc", fn);
    context->characters.mood().params() = p;
    return ENL_OK;
  });
}

enl_result enl_context_get_affect_desc(const enl_context* context, enl_affect_desc* out_desc) {
  return enliven::bridge::Guarded(context, "enl_context_get_affect_desc", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_get_affect_desc";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_desc, "out_desc", fn));
    const mood::AffectParams& p = context->characters.mood().params();
    *out_desc = enl_affect_desc{p.emotion_rise_s, p.emotion_decay_s, p.mood_s, p.pain_rise_s,
                                p.pain_fall_s,    p.fatigue_rise_s,  p.fatigue_fall_s};
    return ENL_OK;
  });
}

const char* enl_builtin_profile_json(void) { return mood::DefaultProfileJson().data(); }

enl_result enl_profile_create_from_json(enl_context* context, const char* json,
                                        const char* name_for_errors, enl_profile* out_profile,
                                        enl_profile_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_profile_create_from_json", [&]() -> enl_result {
    return Create(context, json, nullptr, name_for_errors, out_profile, out_error,
                  "enl_profile_create_from_json");
  });
}

enl_result enl_profile_create_from_file(enl_context* context, const char* path,
                                        enl_profile* out_profile, enl_profile_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_profile_create_from_file", [&]() -> enl_result {
    return Create(context, nullptr, path, nullptr, out_profile, out_error,
                  "enl_profile_create_from_file");
  });
}

enl_result enl_profile_reload_from_json(enl_context* context, enl_profile profile,
                                        const char* json, const char* name_for_errors,
                                        enl_profile_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_profile_reload_from_json", [&]() -> enl_result {
    return Reload(context, profile, json, nullptr, name_for_errors, out_error,
                  "enl_profile_reload_from_json");
  });
}

enl_result enl_profile_reload_from_file(enl_context* context, enl_profile profile,
                                        const char* path, enl_profile_error* out_error) {
  return enliven::bridge::Guarded(context, "enl_profile_reload_from_file", [&]() -> enl_result {
    return Reload(context, profile, nullptr, path, nullptr, out_error,
                  "enl_profile_reload_from_file");
  });
}

enl_result enl_profile_destroy(enl_context* context, enl_profile profile) {
  return enliven::bridge::Guarded(context, "enl_profile_destroy", [&]() -> enl_result {
    constexpr const char* fn = "enl_profile_destroy";
    ENL_TRY(CheckContext(context, fn));
    int32_t slot;
    ENL_TRY(ResolveProfile(context, profile, fn, &slot));
    if (slot == 0)
      return Fail(ENL_ERROR_INVALID_HANDLE, "%s: the built-in profile cannot be destroyed", fn);
    auto& stage = context->characters.mood();
    stage.ResetSlot(static_cast<uint32_t>(slot));
    stage.profiles().Remove(slot);
    return ENL_OK;
  });
}

enl_result enl_character_set_profile(enl_context* context, enl_character character,
                                     enl_profile profile) {
  return enliven::bridge::Guarded(context, "enl_character_set_profile", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_profile";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    int32_t slot;
    ENL_TRY(ResolveProfile(context, profile, fn, &slot));
    context->characters.mood().SetProfileSlot(i, static_cast<uint32_t>(slot));
    return ENL_OK;
  });
}

enl_result enl_character_set_profile_override(enl_context* context, enl_character character,
                                              const char* output, float base) {
  return enliven::bridge::Guarded(context, "enl_character_set_profile_override", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_profile_override";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(output, "output", fn));
    const auto index = mood::FindProfileOutput(output);
    if (!index)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown output '%s'", fn, output);
    ENL_TRY(CheckRange(base, mood::ProfileOutputMin(*index), mood::ProfileOutputMax(*index),
                       output, fn));
    try {
      mood::ProfileOverrides& o = context->characters.mood().overrides(i);
      if (!o.SetBase(*index, base))
        return Fail(ENL_ERROR_CAPACITY, "%s: the character already has %d overrides", fn,
                    mood::kMaxProfileBaseOverrides);
      return ENL_OK;
    } catch (const std::bad_alloc&) {
      return Fail(ENL_ERROR_OUT_OF_MEMORY, "%s: out of memory", fn);
    }
  });
}

enl_result enl_character_clear_profile_overrides(enl_context* context, enl_character character) {
  return enliven::bridge::Guarded(context, "enl_character_clear_profile_overrides", [&]() -> enl_result {
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, "enl_character_clear_profile_overrides", &i));
    context->characters.mood().ClearOverrides(i);
    return ENL_OK;
  });
}

}  // extern "C"
