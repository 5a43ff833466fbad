// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
// Gaze: attention targets, world transforms, facing, eye outputs, wander, limits.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "c_api_checks.h"
#include "c_api_inputs.h"
#include "enliven/runtime/pose_math.h"

using enliven::bridge::CheckContext;
using enliven::bridge::CheckPointer;
using enliven::bridge::CheckRange;
using enliven::bridge::Fail;
using enliven::bridge::Finite;
using enliven::bridge::ResolveCharacter;
using enliven::runtime::GazeSettings;
using enliven::runtime::kDeg;

namespace {

// One desc field against its limits; names it in the error.
struct Field {
  const char* name;
  float value, lo, hi;
};

enl_result CheckFields(std::initializer_list<Field> fields, const char* fn) {
  for (const Field& f : fields) ENL_TRY(CheckRange(f.value, f.lo, f.hi, f.name, fn));
  return ENL_OK;
}

void ToSettings(const enl_gaze_desc& d, GazeSettings& s) {
  auto& g = s.gaze;
  g.chain_limits.yaw_min = -d.head_yaw_limit_deg * kDeg;
  g.chain_limits.yaw_max = d.head_yaw_limit_deg * kDeg;
  g.chain_limits.pitch_up = d.head_pitch_up_limit_deg * kDeg;
  g.chain_limits.pitch_down = d.head_pitch_down_limit_deg * kDeg;
  g.eye_yaw_limit = d.eye_yaw_limit_deg * kDeg;
  g.eye_pitch_up_limit = d.eye_pitch_up_limit_deg * kDeg;
  g.eye_pitch_down_limit = d.eye_pitch_down_limit_deg * kDeg;
  g.eyes_only_amplitude = d.eyes_only_deg * kDeg;
  // The two angles the job derives from the eyes-only threshold keep their default
  // relation to it (gaze.h): settle at 10 deg, idle radius 14 deg, both at most the
  // threshold (the idle radius at most threshold / sqrt 2).
  g.eye_settle_offset = std::min(10.0f * kDeg, g.eyes_only_amplitude);
  g.idle_eye_radius = std::min(14.0f * kDeg, g.eyes_only_amplitude * 0.7071f);
  g.eye_max_speed = d.eye_speed_deg_s * kDeg;
  g.head_max_yaw_speed = d.head_yaw_speed_deg_s * kDeg;
  g.head_max_pitch_speed = d.head_pitch_speed_deg_s * kDeg;
  g.neck_share = d.neck_share;
  s.vergence_speed = d.vergence_speed_deg_s * kDeg;
  s.shift_blink_threshold = d.shift_blink_threshold_deg * kDeg;
  s.shift_blink_probability = d.shift_blink_probability;
  s.tracking_noise_scale = d.tracking_noise_scale;
  s.lid_follow_down = d.lid_follow_down;
  s.lid_follow_up = d.lid_follow_up;
  s.Derive();
}

enl_gaze_desc FromSettings(const GazeSettings& s) {
  const auto& g = s.gaze;
  enl_gaze_desc d;
  d.head_yaw_limit_deg = g.chain_limits.yaw_max / kDeg;
  d.head_pitch_up_limit_deg = g.chain_limits.pitch_up / kDeg;
  d.head_pitch_down_limit_deg = g.chain_limits.pitch_down / kDeg;
  d.eye_yaw_limit_deg = g.eye_yaw_limit / kDeg;
  d.eye_pitch_up_limit_deg = g.eye_pitch_up_limit / kDeg;
  d.eye_pitch_down_limit_deg = g.eye_pitch_down_limit / kDeg;
  d.eyes_only_deg = g.eyes_only_amplitude / kDeg;
  d.eye_speed_deg_s = g.eye_max_speed / kDeg;
  d.head_yaw_speed_deg_s = g.head_max_yaw_speed / kDeg;
  d.head_pitch_speed_deg_s = g.head_max_pitch_speed / kDeg;
  d.neck_share = g.neck_share;
  d.vergence_speed_deg_s = s.vergence_speed / kDeg;
  d.shift_blink_threshold_deg = s.shift_blink_threshold / kDeg;
  d.shift_blink_probability = s.shift_blink_probability;
  d.tracking_noise_scale = s.tracking_noise_scale;
  d.lid_follow_down = s.lid_follow_down;
  d.lid_follow_up = s.lid_follow_up;
  return d;
}

}  // namespace

extern "C" {

enl_result enl_character_set_world_transform(enl_context* context, enl_character character,
                                             int32_t space, const float matrix[16]) {
  return enliven::bridge::Guarded(context, "enl_character_set_world_transform", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_world_transform";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(matrix, "matrix", fn));
    if (space != ENL_WORLD_ROOT && space != ENL_WORLD_NECK_PARENT)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown space %d", fn, static_cast<int>(space));
    if (!Finite(matrix, 16))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: the matrix has a non-finite element", fn);
    if (matrix[3] != 0.0f || matrix[7] != 0.0f || matrix[11] != 0.0f || matrix[15] != 1.0f)
      return Fail(ENL_ERROR_INVALID_ARGUMENT,
                  "%s: not an affine column-major matrix (its last row must be 0 0 0 1)", fn);
    const glm::mat4 m = glm::make_mat4(matrix);
    const glm::mat3 linear(m);
    const float det = glm::determinant(linear);
    const float norm = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
    if (!(det > 1e-6f * norm))
      return Fail(ENL_ERROR_INVALID_ARGUMENT,
                  "%s: the matrix is singular or mirroring (determinant %g)", fn,
                  static_cast<double>(det));
    enliven::runtime::GazeStage& gaze = context->characters.gaze();
    gaze.world(i) = m;
    gaze.input(i).world_is_chain_parent = space == ENL_WORLD_NECK_PARENT ? 1 : 0;
    return ENL_OK;
  });
}

enl_result enl_character_set_attention_target(enl_context* context, enl_character character,
                                              const float position[3]) {
  return enliven::bridge::Guarded(context, "enl_character_set_attention_target", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_attention_target";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(position, "position", fn));
    if (!Finite(position, 3)) return enliven::bridge::FailNotFinite("the position", fn);
    enliven::bridge::ApplyAttentionTarget(context->characters, i, position);
    return ENL_OK;
  });
}

enl_result enl_character_clear_attention_target(enl_context* context, enl_character character) {
  return enliven::bridge::Guarded(context, "enl_character_clear_attention_target", [&]() -> enl_result {
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, "enl_character_clear_attention_target", &i));
    enliven::bridge::ClearAttentionTarget(context->characters, i);
    return ENL_OK;
  });
}

enl_result enl_character_set_facing(enl_context* context, enl_character character,
                                    const float forward[3], const float up[3]) {
  return enliven::bridge::Guarded(context, "enl_character_set_facing", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_facing";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(forward, "forward", fn));
    ENL_TRY(CheckPointer(up, "up", fn));
    if (!Finite(forward, 3) || !Finite(up, 3))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: forward and up must be finite", fn);
    using enliven::runtime::UnitDirection;
    enliven::animation::HeadAxes axes;
    if (!UnitDirection(glm::vec3(forward[0], forward[1], forward[2]), &axes.forward) ||
        !UnitDirection(glm::vec3(up[0], up[1], up[2]), &axes.up))
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: forward and up must not be zero", fn);
    if (std::abs(glm::dot(axes.forward, axes.up)) > 1.7e-3f)  // sin(0.1 deg)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: forward and up are not perpendicular", fn);
    // Remove the remaining tilt so that the basis is exactly orthonormal.
    axes.up = glm::normalize(axes.up - glm::dot(axes.up, axes.forward) * axes.forward);
    context->characters.gaze().input(i).facing = axes;
    return ENL_OK;
  });
}

enl_result enl_character_set_eye_output(enl_context* context, enl_character character,
                                        int32_t output) {
  return enliven::bridge::Guarded(context, "enl_character_set_eye_output", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_eye_output";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    if (output < ENL_EYE_OUTPUT_AUTO || output > ENL_EYE_OUTPUT_BOTH)
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: unknown eye output %d", fn,
                  static_cast<int>(output));
    context->characters.gaze().input(i).eye_output =
        static_cast<enliven::runtime::EyeOutput>(output);
    return ENL_OK;
  });
}

enl_result enl_character_set_gaze_wander(enl_context* context, enl_character character,
                                         float saccades_per_minute, float amplitude_scale) {
  return enliven::bridge::Guarded(context, "enl_character_set_gaze_wander", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_set_gaze_wander";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckFields({{"saccades_per_minute", saccades_per_minute, 0.0f, 240.0f},
                         {"amplitude_scale", amplitude_scale, 0.0f, 2.0f}},
                        fn));
    auto& d = context->characters.mood().game(i);
    d.wander_rate = saccades_per_minute;
    d.wander_amplitude = amplitude_scale;
    return ENL_OK;
  });
}

enl_result enl_character_get_gaze(const enl_context* context, enl_character character,
                                  enl_gaze_state* out_state) {
  return enliven::bridge::Guarded(context, "enl_character_get_gaze", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_gaze";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_state, "out_state", fn));
    const auto& stage = context->characters.gaze();
    const auto& frame = stage.frame(i);
    const auto& joints = stage.joints(i);
    const auto& pose = context->characters.pose(i);
    const glm::mat4 pw = stage.ChainParentWorld(i, pose);
    glm::mat3 rotation;
    enliven::animation::RigidRotation(pw, rotation);  // validated when set: never singular
    const glm::vec3 dir = glm::normalize(rotation * frame.direction_p);
    const glm::vec3 origin(pw * glm::vec4(frame.eye_mid_p, 1.0f));
    enl_gaze_state s{};
    for (int k = 0; k < 3; ++k) {
      s.direction[k] = dir[k];
      s.origin[k] = origin[k];
    }
    s.yaw_deg = joints.gaze_yaw / kDeg;
    s.pitch_deg = joints.gaze_pitch / kDeg;
    s.head_yaw_deg = (joints.neck_yaw + joints.head_yaw) / kDeg;
    s.head_pitch_deg = (joints.neck_pitch + joints.head_pitch) / kDeg;
    for (int e = 0; e < 2; ++e) {
      s.eye_yaw_deg[e] = frame.eye_yaw[e] / kDeg;
      s.eye_pitch_deg[e] = frame.eye_pitch[e] / kDeg;
    }
    s.tracking = frame.tracking;
    s.time_on_target = frame.time_on_target;
    s.has_target = stage.input(i).has_target;
    s.target_within_limits = frame.reachable;
    s.averting = frame.averting;
    s.in_saccade = stage.saccades(i).in_saccade;
    s.saccade_count = stage.saccades(i).saccade_count;
    *out_state = s;
    return ENL_OK;
  });
}

enl_result enl_character_get_eyelids(const enl_context* context, enl_character character,
                                     enl_eyelid_state* out_state) {
  return enliven::bridge::Guarded(context, "enl_character_get_eyelids", [&]() -> enl_result {
    constexpr const char* fn = "enl_character_get_eyelids";
    uint32_t i;
    ENL_TRY(ResolveCharacter(context, character, fn, &i));
    ENL_TRY(CheckPointer(out_state, "out_state", fn));
    const auto& frame = context->characters.gaze().frame(i);
    for (int e = 0; e < 2; ++e) {
      out_state->blink[e] = context->characters.blink_closure(i, e);
      out_state->gaze_lowering[e] = frame.lid_down[e];
    }
    return ENL_OK;
  });
}

enl_result enl_context_set_gaze_desc(enl_context* context, const enl_gaze_desc* desc) {
  return enliven::bridge::Guarded(context, "enl_context_set_gaze_desc", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_set_gaze_desc";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(desc, "desc", fn));
    const enl_gaze_desc& d = *desc;
    ENL_TRY(CheckFields(
        {{"head_yaw_limit_deg", d.head_yaw_limit_deg, 0.0f, 120.0f},
         {"head_pitch_up_limit_deg", d.head_pitch_up_limit_deg, 0.0f, 60.0f},
         {"head_pitch_down_limit_deg", d.head_pitch_down_limit_deg, 0.0f, 60.0f},
         {"eye_yaw_limit_deg", d.eye_yaw_limit_deg, 1.0f, 55.0f},
         {"eye_pitch_up_limit_deg", d.eye_pitch_up_limit_deg, 1.0f, 55.0f},
         {"eye_pitch_down_limit_deg", d.eye_pitch_down_limit_deg, 1.0f, 55.0f},
         {"eyes_only_deg", d.eyes_only_deg, 0.0f, d.eye_yaw_limit_deg},
         {"eye_speed_deg_s", d.eye_speed_deg_s, 50.0f, 2000.0f},
         {"head_yaw_speed_deg_s", d.head_yaw_speed_deg_s, 10.0f, 2000.0f},
         {"head_pitch_speed_deg_s", d.head_pitch_speed_deg_s, 10.0f, 2000.0f},
         {"neck_share", d.neck_share, 0.0f, 1.0f},
         {"vergence_speed_deg_s", d.vergence_speed_deg_s, 1.0f, 200.0f},
         {"shift_blink_threshold_deg", d.shift_blink_threshold_deg, 1.0f, 180.0f},
         {"shift_blink_probability", d.shift_blink_probability, 0.0f, 1.0f},
         {"tracking_noise_scale", d.tracking_noise_scale, 0.0f, 1.0f},
         {"lid_follow_down", d.lid_follow_down, 0.0f, 1.0f},
         {"lid_follow_up", d.lid_follow_up, 0.0f, 1.0f}},
        fn));
    GazeSettings s = context->characters.gaze().settings();
    ToSettings(d, s);
    if (!s.Validate())  // the field limits above keep every derived value valid
      return Fail(ENL_ERROR_INVALID_ARGUMENT, "%s: the desc gives inconsistent settings", fn);
    context->characters.gaze().settings() = s;
    return ENL_OK;
  });
}

enl_result enl_context_get_gaze_desc(const enl_context* context, enl_gaze_desc* out_desc) {
  return enliven::bridge::Guarded(context, "enl_context_get_gaze_desc", [&]() -> enl_result {
    constexpr const char* fn = "enl_context_get_gaze_desc";
    ENL_TRY(CheckContext(context, fn));
    ENL_TRY(CheckPointer(out_desc, "out_desc", fn));
    *out_desc = FromSettings(context->characters.gaze().settings());
    return ENL_OK;
  });
}

}  // extern "C"
