// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/gaze_binding.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "enliven/runtime/pose_math.h"

namespace enliven::runtime {
namespace {

using animation::BoneRole;
using animation::MorphChannel;

constexpr BoneRole kJointRoles[kGazeJointCount] = {BoneRole::kNeck, BoneRole::kHead,
                                                   BoneRole::kLeftEye, BoneRole::kRightEye};
constexpr MorphChannel kMorphs[kGazeMorphCount] = {
    MorphChannel::kEyeLookUpLeft,   MorphChannel::kEyeLookUpRight,  MorphChannel::kEyeLookDownLeft,
    MorphChannel::kEyeLookDownRight, MorphChannel::kEyeLookInLeft,  MorphChannel::kEyeLookInRight,
    MorphChannel::kEyeLookOutLeft,  MorphChannel::kEyeLookOutRight, MorphChannel::kEyeWideLeft,
    MorphChannel::kEyeWideRight};

// Where the eyes sit relative to the head bone of an adult (metres, at the built-in
// character's proportions: 9.5 cm from neck to head pivot): to the side, up and forward
// along the rig's facing. Used only for rigs that have no eye bones, to place the look-at
// pivot and the vergence geometry; scaled by the rig's neck-to-head distance, within
// kHeadScaleRange of an adult's (a stylised or robot head is not a giant's).
constexpr float kEyeFromHeadSide = 0.033f;
constexpr float kEyeFromHeadUp = 0.095f;
constexpr float kEyeFromHeadForward = 0.085f;
constexpr float kNeckToHead = 0.095f;
constexpr float kHeadScaleRange[2] = {0.5f, 2.0f};
// Half the adult interpupillary distance (63 mm mean, Dodgson 2004), for eyes placed at a
// file's single look-at point.
constexpr float kHalfIpd = 0.0315f;

int16_t SlotOf(const std::vector<int32_t>& driven, int32_t bone) {
  for (size_t k = 0; k < driven.size(); ++k)
    if (bone >= 0 && driven[k] == bone) return static_cast<int16_t>(k);
  return static_cast<int16_t>(driven.size());
}

}  // namespace

GazeBinding MakeGazeBinding(const animation::Rig& rig, const animation::RigBinding& binding,
                            const std::vector<int32_t>& driven_bones,
                            const animation::RigFacing& facing) {
  GazeBinding g;
  const std::vector<glm::mat4> model = rig.RestModelMatrices();
  const auto bones = rig.bones();
  int32_t bone[kGazeJointCount];
  for (int j = 0; j < kGazeJointCount; ++j) {
    bone[j] = binding.bone[static_cast<int>(kJointRoles[j])];
    g.slot[j] = SlotOf(driven_bones, bone[j]);
    g.bound[j] = g.slot[j] != static_cast<int16_t>(driven_bones.size());
    g.frame[j] = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  }
  // The chain hangs from the neck's parent; without a neck from the head's, without both
  // from the eyes'.
  int32_t parent = -1;
  for (int j : {kGazeNeck, kGazeHead, kGazeLeftEye}) {
    if (bone[j] >= 0) {
      parent = bones[bone[j]].parent;
      break;
    }
  }
  g.parent_slot = SlotOf(driven_bones, parent);
  g.parent_driven = g.parent_slot != static_cast<int16_t>(driven_bones.size());
  // P is the parent's rest frame without its scale, so that P's units are model units.
  const glm::mat4 parent_full = parent >= 0 ? model[parent] : glm::mat4(1.0f);
  const glm::quat p_rot = RigidRotation(parent_full);
  g.parent_rotation = p_rot;
  g.parent_model = glm::mat4_cast(p_rot);
  g.parent_model[3] = parent_full[3];
  const glm::mat3 p3(parent_full);
  g.parent_scale = glm::vec3(glm::length(p3[0]), glm::length(p3[1]), glm::length(p3[2]));
  const glm::mat4 to_p = glm::inverse(g.parent_model);
  auto position_in_p = [&](int32_t b) { return glm::vec3(to_p * model[b][3]); };

  for (int j = 0; j < kGazeJointCount; ++j) {
    if (bone[j] < 0) continue;
    g.frame[j] = glm::normalize(glm::inverse(p_rot) * RigidRotation(model[bone[j]]));
    if (std::abs(std::abs(g.frame[j].w) - 1.0f) > 1e-7f) g.frames_identity = 0;
  }
  const bool neck = bone[kGazeNeck] >= 0, head = bone[kGazeHead] >= 0;
  g.head_pivot = head ? position_in_p(bone[kGazeHead]) : glm::vec3(0.0f);
  g.neck_pivot = neck ? position_in_p(bone[kGazeNeck]) : g.head_pivot;
  g.has_eye_bones = bone[kGazeLeftEye] >= 0 && bone[kGazeRightEye] >= 0;
  // The facing's axes in P: the character's left (side), up and forward.
  const glm::quat model_to_p = glm::inverse(p_rot);
  const glm::vec3 forward = model_to_p * facing.forward;
  const glm::vec3 up = model_to_p * facing.up;
  const glm::vec3 side = glm::cross(up, forward);
  const animation::RigLookAt& look = rig.source().look_at;
  if (g.has_eye_bones) {
    g.eye[0] = position_in_p(bone[kGazeLeftEye]);
    g.eye[1] = position_in_p(bone[kGazeRightEye]);
  } else if (head && look.has_offset) {
    // The file's own eye point (VRM offsetFromHeadBone, firstPersonBoneOffset): metres in
    // the head bone's rigid frame (VRM forbids scale, so a scale the hierarchy gained since,
    // a re-export's armature, must not stretch it). The eyes sit either side of it.
    const glm::vec3 mid = position_in_p(bone[kGazeHead]) +
                          glm::inverse(p_rot) * (RigidRotation(model[bone[kGazeHead]]) * look.offset_from_head);
    g.eye[0] = mid + kHalfIpd * side;
    g.eye[1] = mid - kHalfIpd * side;
  } else {
    float scale = neck && head ? glm::length(g.head_pivot - g.neck_pivot) / kNeckToHead : 1.0f;
    scale = std::clamp(scale, kHeadScaleRange[0], kHeadScaleRange[1]);
    for (int e = 0; e < 2; ++e) {
      const glm::vec3 offset = (e == 0 ? kEyeFromHeadSide : -kEyeFromHeadSide) * side +
                               kEyeFromHeadUp * up + kEyeFromHeadForward * forward;
      g.eye[e] = g.head_pivot + scale * offset;
    }
  }
  g.eye_mid = 0.5f * (g.eye[0] + g.eye[1]);
  g.ipd = glm::length(g.eye[0] - g.eye[1]);

  // A morph the rig lacks is written to the channel's own slot after the rig's weights
  // (character_pool.h's face_index), where a retarget can still read it.
  const auto morph_count = static_cast<int32_t>(rig.morph_names().size());
  g.has_eye_morphs = 1;
  for (int m = 0; m < kGazeMorphCount; ++m) {
    const int32_t b = binding.morph[static_cast<int>(kMorphs[m])];
    g.morph[m] = b >= 0 ? b : morph_count + static_cast<int32_t>(kMorphs[m]);
    if (m < kEyeWideLeft && b < 0) g.has_eye_morphs = 0;
  }
  return g;
}

}  // namespace enliven::runtime
