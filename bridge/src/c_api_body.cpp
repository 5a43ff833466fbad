// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Body drives (breathing, grip, idle noise) and bone poses fed by the engine.
#include <cmath>

#include "c_api_checks.h"

using enliven::bridge::CheckPointer;
using enliven::bridge::CheckRange;
using enliven::bridge::Fail;
using enliven::bridge::Finite;
using enliven::bridge::ResolveCharacter;

namespace {

enl_result CheckHand(int32_t hand, const char* fn) {
  if (hand != ENL_HAND_LEFT && hand != ENL_HAND_RIGHT)
    return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown hand %d", fn, static_cast<int>(hand));
  return ENL_OK;
}

}  // namespace

extern "C" {

enl_result enl_character_set_breathing(enl_context* context, enl_character character,
                                       float breaths_per_minute, float depth) {
  return enliven::bridge::Guarded(context, "enl_character_set_breathing", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_breathing";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckRange(breaths_per_minute, 4.0f, 40.0f, "breaths_per_minute", fn));
    ENL_TRY(CheckRange(depth, 0.0f, 3.0f, "depth", fn));
    auto& d = context->characters.mood().game(i);
    d.breathing_rate = breaths_per_minute;
    d.breathing_depth = depth;
    return ENL_OK;
  });
}

enl_result enl_character_get_breathing(const enl_context* context, enl_character character,
                                       enl_breathing_state* out_state) {
  return enliven::bridge::Guarded(context, "enl_character_get_breathing", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_breathing";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_state, "out_state", fn));
    const auto& out = context->characters.breathing(i);
    const auto cycle = enliven::animation::CurrentBreathingCycle(context->characters.breathing_state(i));
    out_state->phase = cycle.phase;
    out_state->rate_per_min = cycle.rate_per_min;
    out_state->lung = out.lung;
    out_state->sigh = cycle.sigh ? 1 : 0;
    return ENL_OK;
  });
}

enl_result enl_character_set_grip(enl_context* context, enl_character character, int32_t hand,
                                  float tension) {
  return enliven::bridge::Guarded(context, "enl_character_set_grip", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_grip";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckHand(hand, fn));
    ENL_TRY(CheckRange(tension, 0.0f, 1.0f, "tension", fn));
    context->characters.mood().game(i).grip[hand] = tension;
    return ENL_OK;
  });
}

enl_result enl_character_set_grip_hold(enl_context* context, enl_character character,
                                       int32_t hand, int32_t holding, float hold_tension) {
  return enliven::bridge::Guarded(context, "enl_character_set_grip_hold", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_grip_hold";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckHand(hand, fn));
    if (holding != 0 && holding != 1)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: holding %d is not 0 or 1", fn, holding);
    ENL_TRY(CheckRange(hold_tension, 0.0f, 1.0f, "hold_tension", fn));
    auto& d = context->characters.grip_drives(i);
    d.hold[hand] = static_cast<float>(holding);
    d.hold_tension[hand] = hold_tension;
    return ENL_OK;
  });
}

enl_result enl_character_set_idle_noise(enl_context* context, enl_character character,
                                        float amplitude, float frequency_scale) {
  return enliven::bridge::Guarded(context, "enl_character_set_idle_noise", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_idle_noise";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckRange(amplitude, 0.0f, 5.0f, "amplitude", fn));
    ENL_TRY(CheckRange(frequency_scale, 0.1f, 5.0f, "frequency_scale", fn));
    auto& d = context->characters.mood().game(i);
    d.noise_amplitude = amplitude;
    d.noise_frequency = frequency_scale;
    return ENL_OK;
  });
}

enl_result enl_character_set_input_bones(enl_context* context, enl_character character,
                                         int32_t space, const enl_bone_pose* poses,
                                         uint32_t count) {
  return enliven::bridge::Guarded(context, "enl_character_set_input_bones", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_input_bones";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (space != ENL_BONE_SPACE_LOCAL && space != ENL_BONE_SPACE_OFFSET)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown bone space %d", fn,
                  static_cast<int>(space));
    if (count == 0) return ENL_OK;
    ENL_TRY(CheckPointer(poses, "poses", fn));
    auto& pose = context->characters.mutable_pose(i);
    const auto& rig = *pose.rig;
    // Check everything before changing anything.
    uint32_t slots[64];
    if (count > 64)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: %u poses; at most 64 per call", fn, count);
    for (uint32_t k = 0; k < count; ++k) {
      const enl_bone_pose& p = poses[k];
      uint32_t slot = pose.bone_count();
      for (uint32_t b = 0; b < pose.bone_count(); ++b)
        if (static_cast<uint32_t>(rig.driven_bones[b]) == p.bone_index) slot = b;
      if (slot == pose.bone_count())
        return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: poses[%u].bone_index %u is not a driven bone",
                    fn, k, p.bone_index);
      if (!Finite(p.translation, 3) || !Finite(p.rotation, 4) || !Finite(p.scale, 3))
        return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: poses[%u] is not finite", fn, k);
      const float q = p.rotation[0] * p.rotation[0] + p.rotation[1] * p.rotation[1] +
                      p.rotation[2] * p.rotation[2] + p.rotation[3] * p.rotation[3];
      if (q < 1e-8f)
        return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: poses[%u].rotation is zero", fn, k);
      slots[k] = slot;
    }
    pose.EnsureInputs();  // the first poses fed: Guarded turns bad_alloc into OUT_OF_MEMORY
    for (uint32_t k = 0; k < count; ++k) {
      const enl_bone_pose& p = poses[k];
      enliven::animation::Transform t;
      t.translation = glm::vec3(p.translation[0], p.translation[1], p.translation[2]);
      t.rotation = glm::normalize(glm::quat(p.rotation[3], p.rotation[0], p.rotation[1], p.rotation[2]));
      t.scale = glm::vec3(p.scale[0], p.scale[1], p.scale[2]);
      if (space == ENL_BONE_SPACE_LOCAL)
        t = enliven::animation::OffsetFromRest(rig.rig.bones()[p.bone_index].rest, t);
      pose.inputs[slots[k]] = t;
      pose.has_input[slots[k]] = 1;
    }
    return ENL_OK;
  });
}

enl_result enl_character_clear_input_bones(enl_context* context, enl_character character) {
  return enliven::bridge::Guarded(context, "enl_character_clear_input_bones", [&]() -> enl_result {
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, "enl_character_clear_input_bones", &i));
    auto& pose = context->characters.mutable_pose(i);
    std::fill(pose.has_input.begin(), pose.has_input.end(), uint8_t{0});
    return ENL_OK;
  });
}

}  // extern "C"
