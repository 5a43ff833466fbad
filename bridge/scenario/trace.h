// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What a scenario run records of each character, frame by frame: only what the public C API
// returns (weights, bone poses, the gaze origin) plus what the scenario itself told the
// character (its AI state, its target, where it stands). Measures (measures.h) are computed
// from this and nothing else, so a measured blink is a blink an engine would have rendered.

#include <cstdint>
#include <string>
#include <vector>

#include "enliven/enliven.h"

namespace enliven::scenario {

/// One bone of the rig as the C API describes it (enl_rig_get_bone).
struct RigBone {
  std::string name;
  std::string role;          ///< Enliven's role ("head", "leftEye", ...) or "".
  int32_t parent = -1;       ///< Rig index of the parent; parents come before children.
  int32_t driven_index = -1; ///< Slot in the character's pose, or -1 when not driven.
  float translation[3] = {0, 0, 0};  ///< Rest local transform.
  float rotation[4] = {0, 0, 0, 1};
  float scale[3] = {1, 1, 1};
};

/// An ARKit face channel and the rig morph bound to it (binding report, ENL_BINDING_FACE).
struct FaceChannel {
  std::string channel;  ///< "eyeBlinkLeft", "browDownLeft", ...
  int32_t morph = -1;   ///< Index in the weights.
};

/// Which morph shows one eye's closure, and its weight when that eye is fully closed, so
/// that closure = weight / full. The rig's eyeBlinkLeft/Right morph (full 1) when it binds
/// one; else a morph that the binding report says a blink expression moves (a VRM's "blink"
/// and "blinkLeft" presets: full = the bind weight); morph -1 when nothing shows the blink.
struct LidMorph {
  int32_t morph = -1;
  float full = 1.0f;
  std::string how;  ///< e.g. "eyeBlinkLeft", "expression blink + blinkLeft".
};

/// A character's rig as the C API describes it.
struct RigInfo {
  std::vector<std::string> morph_names;  ///< In weight order.
  std::vector<RigBone> bones;            ///< In rig order.
  std::vector<int32_t> driven;           ///< Rig bone index of each pose slot.
  float forward[3] = {0, 0, 1};          ///< The character's facing in model space.
  float up[3] = {0, 1, 0};
  std::vector<FaceChannel> face;         ///< The ARKit channels the rig binds.
  LidMorph lids[2];                      ///< [ENL_EYE_LEFT], [ENL_EYE_RIGHT].
  /// Rig index of the bone bound to `role`, or -1.
  int32_t FindRole(const std::string& role) const;
  /// Index of morph `name` in the weights, or -1.
  int32_t FindMorph(const std::string& name) const;
  /// Index in the weights of the morph bound to ARKit channel `channel`, or -1.
  int32_t FindFace(const std::string& channel) const;
};

/// Reads the rig of `character` (made on `rig`) through the C API. False with `*error`.
bool ReadRigInfo(const enl_context* context, enl_rig rig, enl_character character,
                 RigInfo* out, std::string* error);

/// What the scenario had told the character at a frame (inputs, for plots and invariants).
struct FrameInputs {
  float fatigue = 0, pain = 0, pleasure = 0, arousal = 0, dominance = 0;
  float emotion[ENL_EMOTION_COUNT] = {};
  int32_t conversation = ENL_CONVERSATION_IDLE;
  bool has_target = false;
  float target[3] = {0, 0, 0};  ///< World space, when has_target.
  /// Records an enl_character_set_state() value (`state` an ENL_STATE_*).
  void SetState(int32_t state, float value);
};

/// One frame of one character.
struct Frame {
  double time = 0;   ///< enl_character_get_time after the update.
  float dt = 0;      ///< The dt of the update that produced it (0 for the first frame).
  std::vector<float> weights;         ///< enl_character_get_morph_weights.
  std::vector<enl_bone_pose> bones;   ///< enl_character_get_bone_poses, ENL_BONE_SPACE_LOCAL.
  enl_gaze_state gaze{};              ///< enl_character_get_gaze (origin, saccade flag...).
  float world[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  ///< Root to world.
  FrameInputs inputs;
};

/// Reads what the C API returns of `character` now (time, weights, LOCAL bone poses, gaze)
/// into `out`, sized from `rig`; the caller sets dt, world and inputs. False with `*error`
/// when a call is refused.
bool CaptureFrame(const enl_context* context, enl_character character, const RigInfo& rig,
                  Frame* out, std::string* error);

/// Everything recorded of one character.
struct CharacterTrace {
  std::string id;
  RigInfo rig;
  enl_gaze_desc gaze_desc = ENL_GAZE_DESC_DEFAULT;  ///< The context's limits and speeds.
  std::vector<Frame> frames;  ///< frames[0] is the pose before the first update.
};

/// A run: every character's trace.
struct Trace {
  std::vector<CharacterTrace> characters;
  /// The trace of character `id`, or null.
  const CharacterTrace* Find(const std::string& id) const;
};

}  // namespace enliven::scenario
