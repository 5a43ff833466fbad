// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What the AI sets on a character (state targets, emotions, the attention target, the
// conversation mode, the level of detail): the limits, the refusals and the writes, shared
// by the single calls (enl_character_set_state, _set_emotion, _set_attention_target,
// _clear_attention_target, _set_conversation_mode, _set_lod) and enl_set_character_inputs,
// so that a value one refuses the other refuses with the same words.
// A check is a predicate (cheap, no formatting: the bulk call runs it for every field of
// thousands of entries) and a Fail* that writes the message naming `what`, which the caller
// formats only once something failed.

#include <cmath>

#include "c_api_checks.h"
#include "enliven/mood/affect.h"

namespace enliven::bridge {

inline constexpr int32_t kStateCount = 5;  // enl_state

/// A state's target limits and its name in messages, by enl_state.
struct StateLimits {
  const char* name;
  float lo, hi;
  float mood::AffectTargets::*field;
};
inline constexpr StateLimits kStateLimits[kStateCount] = {
    {"fatigue", 0.0f, 1.0f, &mood::AffectTargets::fatigue},
    {"pain", 0.0f, 1.0f, &mood::AffectTargets::pain},
    {"pleasure", -1.0f, 1.0f, &mood::AffectTargets::pleasure},
    {"arousal", -1.0f, 1.0f, &mood::AffectTargets::arousal},
    {"dominance", -1.0f, 1.0f, &mood::AffectTargets::dominance},
};
static_assert(ENL_STATE_FATIGUE == 0 && ENL_STATE_DOMINANCE == kStateCount - 1,
              "kStateLimits follows enl_state");

/// An emotion's target intensity. [Limit: 0..1]
inline constexpr float kIntensityMin = 0.0f, kIntensityMax = 1.0f;

inline bool IsState(int32_t state) { return state >= 0 && state < kStateCount; }
inline bool IsConversationMode(int32_t mode) {
  return mode == ENL_CONVERSATION_IDLE || mode == ENL_CONVERSATION_LISTENING ||
         mode == ENL_CONVERSATION_SPEAKING;
}
inline bool IsLod(int32_t lod) { return lod >= 0 && lod < static_cast<int32_t>(kLodCount); }

// The refusals; `what` names the value ("mode", "inputs[3].conversation_mode").
inline enl_result FailNotFinite(const char* what, const char* fn) {
  return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: %s is not finite", fn, what);
}
inline enl_result FailConversationMode(int32_t mode, const char* what, const char* fn) {
  return Fail(ENL_ERROR_INVALID_ARGUMENT,
              "%s: %s %d is not a conversation mode (0 idle, 1 listening, 2 speaking)", fn, what,
              static_cast<int>(mode));
}
inline enl_result FailLod(int32_t lod, const char* what, const char* fn) {
  return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: %s %d is not a level of detail (0..%d)", fn, what,
              static_cast<int>(lod), static_cast<int>(kLodCount) - 1);
}

// The writes, once everything is checked; none can fail.
inline void ApplyState(CharacterPool& pool, uint32_t i, int32_t state, float value) {
  pool.mood().targets(i).*kStateLimits[state].field = value;
}
inline void ApplyEmotion(CharacterPool& pool, uint32_t i, int32_t emotion, float intensity) {
  pool.mood().targets(i).emotion[emotion] = intensity;
}
inline void ApplyAttentionTarget(CharacterPool& pool, uint32_t i, const float position[3]) {
  GazeInput& in = pool.gaze().input(i);
  in.target = glm::vec3(position[0], position[1], position[2]);
  in.has_target = 1;
}
inline void ClearAttentionTarget(CharacterPool& pool, uint32_t i) {
  pool.gaze().input(i).has_target = 0;
}
inline void ApplyConversationMode(CharacterPool& pool, uint32_t i, int32_t mode) {
  pool.ai(i).mode = static_cast<mood::ConversationMode>(mode);
}
inline void ApplyLod(CharacterPool& pool, uint32_t i, int32_t lod) {
  pool.SetLod(i, static_cast<Lod>(lod));
}

}  // namespace enliven::bridge
