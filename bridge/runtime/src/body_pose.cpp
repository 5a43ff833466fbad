// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#include "enliven/runtime/body_pose.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "enliven/runtime/pose_math.h"

namespace enliven::runtime {
namespace {

using animation::BoneRole;

struct FingerRole {
  BoneRole role;
  uint8_t hand, finger, joint;
};

// Grip's fingers are thumb 0, index 1, middle 2, ring 3, little 4; its joint levels run
// from the hand outwards (0..2). A role the rig does not bind is skipped.
constexpr FingerRole kFingerRoles[] = {
    {BoneRole::kLeftThumbMetacarpal, 0, 0, 0},
    {BoneRole::kLeftThumbProximal, 0, 0, 1},
    {BoneRole::kLeftThumbDistal, 0, 0, 2},
    {BoneRole::kLeftIndexProximal, 0, 1, 0},
    {BoneRole::kLeftIndexIntermediate, 0, 1, 1},
    {BoneRole::kLeftIndexDistal, 0, 1, 2},
    {BoneRole::kLeftMiddleProximal, 0, 2, 0},
    {BoneRole::kLeftMiddleIntermediate, 0, 2, 1},
    {BoneRole::kLeftMiddleDistal, 0, 2, 2},
    {BoneRole::kLeftRingProximal, 0, 3, 0},
    {BoneRole::kLeftRingIntermediate, 0, 3, 1},
    {BoneRole::kLeftRingDistal, 0, 3, 2},
    {BoneRole::kLeftLittleProximal, 0, 4, 0},
    {BoneRole::kLeftLittleIntermediate, 0, 4, 1},
    {BoneRole::kLeftLittleDistal, 0, 4, 2},
    {BoneRole::kRightThumbMetacarpal, 1, 0, 0},
    {BoneRole::kRightThumbProximal, 1, 0, 1},
    {BoneRole::kRightThumbDistal, 1, 0, 2},
    {BoneRole::kRightIndexProximal, 1, 1, 0},
    {BoneRole::kRightIndexIntermediate, 1, 1, 1},
    {BoneRole::kRightIndexDistal, 1, 1, 2},
    {BoneRole::kRightMiddleProximal, 1, 2, 0},
    {BoneRole::kRightMiddleIntermediate, 1, 2, 1},
    {BoneRole::kRightMiddleDistal, 1, 2, 2},
    {BoneRole::kRightRingProximal, 1, 3, 0},
    {BoneRole::kRightRingIntermediate, 1, 3, 1},
    {BoneRole::kRightRingDistal, 1, 3, 2},
    {BoneRole::kRightLittleProximal, 1, 4, 0},
    {BoneRole::kRightLittleIntermediate, 1, 4, 1},
    {BoneRole::kRightLittleDistal, 1, 4, 2},
};

glm::vec3 Position(const glm::mat4& m) { return glm::vec3(m[3]); }

// One metre along the character's up in a parent's space (its units and axes). A parent
// with a collapsed axis (a zero scale on it or above it, as glTF files hide nodes) has no
// inverse: then the lift follows its rotation alone, at the rig's units. Found by fuzz_gltf:
// the inverse gave NaN shoulder translations.
glm::vec3 UpInParent(const glm::mat4& parent_model, const glm::vec3& up) {
  const glm::vec3 lift = glm::inverse(glm::mat3(parent_model)) * up;
  if (std::isfinite(lift.x) && std::isfinite(lift.y) && std::isfinite(lift.z)) return lift;
  return glm::inverse(RigidRotation(parent_model)) * up;
}

// A small rotation about the character's axes (x about its left, y up, z forward), in a
// bone's local axes; `identity`: the bone's axes are the character's (no product).
inline glm::quat SmallRotationIn(const glm::mat3& axes, bool identity, float x, float y, float z) {
  if (identity) return SmallRotation(x, y, z);
  const glm::vec3 v = axes * glm::vec3(x, y, z);
  return SmallRotation(v.x, v.y, v.z);
}

bool IsIdentity(const glm::mat3& m) { return m == glm::mat3(1.0f); }

}  // namespace

BodyBinding MakeBodyBinding(const animation::Rig& rig, const animation::RigBinding& binding,
                            const std::vector<int32_t>& driven_bones,
                            const animation::RigFacing& facing) {
  BodyBinding body;
  const auto scratch = static_cast<int16_t>(driven_bones.size());
  body.slot.fill(scratch);
  for (int r = 0; r < animation::kBoneRoleCount; ++r) {
    for (size_t k = 0; k < driven_bones.size(); ++k)
      if (binding.bone[r] >= 0 && driven_bones[k] == binding.bone[r])
        body.slot[r] = static_cast<int16_t>(k);
  }
  // Flexion axis per hand, in model space: perpendicular to the fingers and to the palm
  // normal, which for a hand at rest points towards the body (the hips). Curling by a
  // positive angle about it brings the fingertips towards the palm.
  const std::vector<glm::mat4> model = rig.RestModelMatrices();
  auto at = [&](BoneRole role) -> const glm::mat4* {
    const int32_t b = binding.bone[static_cast<int>(role)];
    return b >= 0 ? &model[b] : nullptr;
  };
  const BoneRole hands[2] = {BoneRole::kLeftHand, BoneRole::kRightHand};
  const BoneRole middles[2] = {BoneRole::kLeftMiddleProximal, BoneRole::kRightMiddleProximal};
  glm::vec3 axis_model[2] = {glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)};
  const glm::mat4* hips = at(BoneRole::kHips);
  for (int h = 0; h < 2; ++h) {
    const glm::mat4* hand = at(hands[h]);
    const glm::mat4* middle = at(middles[h]);
    if (!hand || !middle || !hips) continue;
    const glm::vec3 along = Position(*middle) - Position(*hand);
    const glm::vec3 to_body = Position(*hips) - Position(*hand);
    const glm::vec3 axis = glm::cross(along, to_body);
    if (glm::length(axis) > 1e-6f) axis_model[h] = glm::normalize(axis);
  }
  // The character's axes in each body bone's local frame, and the shoulders' lift in
  // their parents' units.
  const glm::mat3 character_axes(glm::cross(facing.up, facing.forward), facing.up, facing.forward);
  auto axes_of = [&](BoneRole role) {
    const glm::mat4* m = at(role);
    return m ? glm::mat3_cast(glm::inverse(RigidRotation(*m))) * character_axes : character_axes;
  };
  body.chest_axes = axes_of(BoneRole::kChest);
  body.chest_axes_identity = IsIdentity(body.chest_axes) ? 1 : 0;
  const BoneRole shoulders[2] = {BoneRole::kLeftShoulder, BoneRole::kRightShoulder};
  const auto bones = rig.bones();
  for (int h = 0; h < 2; ++h) {
    body.shoulder_axes[h] = axes_of(shoulders[h]);
    body.shoulder_axes_identity[h] = IsIdentity(body.shoulder_axes[h]) ? 1 : 0;
    const int32_t b = binding.bone[static_cast<int>(shoulders[h])];
    if (b >= 0 && bones[b].parent >= 0)
      body.shoulder_lift[h] = UpInParent(model[bones[b].parent], facing.up);
    else if (b >= 0)
      body.shoulder_lift[h] = facing.up;
  }
  // The slots that move or scale, each with its own entry (unbound roles share the
  // scratch slot's); every other slot reads the shared rest entry.
  body.moves.index.assign(driven_bones.size() + 1, 0xFFFF);
  auto move_entry = [&](int16_t slot) {
    uint16_t& m = body.moves.index[static_cast<size_t>(slot)];
    if (m == 0xFFFF) m = body.moves.count++;
    return m;
  };
  auto role_slot = [&](BoneRole role) { return body.slot[static_cast<int>(role)]; };
  body.breastbone_move = move_entry(role_slot(BoneRole::kBreastbone));
  body.shoulder_move[0] = move_entry(role_slot(BoneRole::kLeftShoulder));
  body.shoulder_move[1] = move_entry(role_slot(BoneRole::kRightShoulder));
  move_entry(scratch);
  for (uint16_t& m : body.moves.index)
    if (m == 0xFFFF) m = body.moves.count;
  for (const FingerRole& f : kFingerRoles) {
    const int32_t b = binding.bone[static_cast<int>(f.role)];
    if (b < 0 || body.slot[static_cast<int>(f.role)] == scratch) continue;
    // The local frame of a bone is its model rest rotation (without the rig's scale).
    const glm::quat rest = RigidRotation(model[b]);
    const glm::vec3 local = glm::normalize(glm::inverse(rest) * axis_model[f.hand]);
    const auto curl = static_cast<uint8_t>(
        (f.hand * animation::kGripFingerCount + f.finger) * animation::kGripJointCount + f.joint);
    body.fingers.push_back({body.slot[static_cast<int>(f.role)], curl, local});
  }
  return body;
}

void ComposeBodyPose(const BodyBinding& body, const animation::BreathingOutput& breathing,
                     const GripBlock& grip, const IdleNoiseRows& noise, int lane, bool fingers,
                     const PoseRefs& pose) {
  auto slot = [&](BoneRole r) { return body.slot[static_cast<int>(r)]; };
  auto n = [&](int row) { return noise.now[row][lane]; };
  pose.scales[body.breastbone_move] =
      glm::vec3(breathing.breastbone_scale[0], breathing.breastbone_scale[1],
                breathing.breastbone_scale[2]);
  pose.rotations[slot(BoneRole::kChest)] =
      SmallRotationIn(body.chest_axes, body.chest_axes_identity != 0,
                      n(kNoiseChest) + breathing.chest_pitch_rad, n(kNoiseChest + 1),
                      n(kNoiseChest + 2));
  const int16_t ls = slot(BoneRole::kLeftShoulder);
  pose.translations[body.shoulder_move[0]] = breathing.shoulder_lift_m * body.shoulder_lift[0];
  pose.rotations[ls] = SmallRotationIn(body.shoulder_axes[0], body.shoulder_axes_identity[0] != 0,
                                       n(kNoiseLeftShoulder), n(kNoiseLeftShoulder + 1),
                                       n(kNoiseLeftShoulder + 2));
  const int16_t rs = slot(BoneRole::kRightShoulder);
  pose.translations[body.shoulder_move[1]] = breathing.shoulder_lift_m * body.shoulder_lift[1];
  pose.rotations[rs] = SmallRotationIn(body.shoulder_axes[1], body.shoulder_axes_identity[1] != 0,
                                       n(kNoiseRightShoulder), n(kNoiseRightShoulder + 1),
                                       n(kNoiseRightShoulder + 2));
  // The neck and head (with their noise) are the gaze stage's: it turns them and scales
  // their noise down while the character tracks a target.
  if (!fingers) return;
  // Each bound joint's rotation about its bend axis, from the sine and cosine of its half
  // curl, which the grip pass found with its run (grip_pass.h).
  for (const BodyBinding::FingerJoint& f : body.fingers) {
    const float s = grip.sin_half[f.curl][lane];
    pose.rotations[f.slot] =
        glm::quat(grip.cos_half[f.curl][lane], f.axis.x * s, f.axis.y * s, f.axis.z * s);
  }
}

void RestBodyPose(const BodyBinding& body, bool fingers_only, PoseBuffers& pose) {
  for (const BodyBinding::FingerJoint& f : body.fingers)
    pose.SetOffset(static_cast<uint32_t>(f.slot), animation::Transform{});
  if (fingers_only) return;
  for (BoneRole r : {BoneRole::kBreastbone, BoneRole::kChest, BoneRole::kLeftShoulder,
                     BoneRole::kRightShoulder})
    pose.SetOffset(static_cast<uint32_t>(body.slot[static_cast<int>(r)]), animation::Transform{});
}

}  // namespace enliven::runtime
