// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Turns the body controllers' outputs into bone offsets of one rig: the breastbone's
// breathing scale, chest/shoulder breathing and idle noise, and finger curls about each
// finger's flexion axis. (Neck and head, with their noise, are the gaze stage's.)

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat3x3.hpp>

#include "enliven/animation/binding.h"
#include "enliven/animation/breathing.h"
#include "enliven/animation/grip.h"
#include "enliven/animation/idle_noise.h"
#include "enliven/animation/rig.h"
#include "enliven/runtime/grip_columns.h"
#include "enliven/runtime/noise_columns.h"
#include "enliven/runtime/pose_buffers.h"

namespace enliven::runtime {

/// Per-rig tables that the body pose needs, computed once when the rig is added.
struct BodyBinding {
  /// Index into the character's bone offsets per role; the scratch slot when unbound.
  std::array<int16_t, animation::kBoneRoleCount> slot{};
  /// One curled finger joint: which offset it is, which curl it takes, about which axis.
  struct FingerJoint {
    int16_t slot;
    uint8_t curl;    ///< GripOutput::curl_rad's index, flattened ([hand][finger][joint]).
    glm::vec3 axis;  ///< Flexion axis in the bone's local rest frame (unit).
  };
  std::vector<FingerJoint> fingers;
  /// The chest's and shoulders' motion is given about the character's own axes (pitch
  /// about its left, yaw about up, roll about forward); these turn such a small rotation
  /// vector into each bone's local axes: R_rest^-1 * [left up forward]. The identity for
  /// rigs whose bones carry no rest rotation (the built-in one).
  glm::mat3 chest_axes{1.0f};
  std::array<glm::mat3, 2> shoulder_axes{glm::mat3(1.0f), glm::mat3(1.0f)};
  /// Those axes are exactly the identity: the per-frame pass skips the product.
  uint8_t chest_axes_identity = 1;
  std::array<uint8_t, 2> shoulder_axes_identity{1, 1};
  /// One metre of shoulder lift along the character's up, in each shoulder's parent
  /// space: the rig's own units (a 0.01 armature makes it 100 units).
  std::array<glm::vec3, 2> shoulder_lift{glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)};
  /// The slots that can move or scale (pose_buffers.h): the breastbone, the shoulders and
  /// the scratch slot (unbound roles write there), and each one's entry, which stays the
  /// same when a pose makes every slot movable.
  MoveTable moves;
  uint16_t breastbone_move = 0;
  std::array<uint16_t, 2> shoulder_move{};
};

/// `driven_bones` are the rig bone indices of the character's offsets, in order.
/// `facing` is the rig's model-space facing (binding.h's DetectFacing).
BodyBinding MakeBodyBinding(const animation::Rig& rig, const animation::RigBinding& binding,
                            const std::vector<int32_t>& driven_bones,
                            const animation::RigFacing& facing);

/// Writes the offsets of the bones the body controllers own into `pose` (whose bones are
/// the driven bones plus the scratch slot that unbound roles write to): the breastbone's
/// scale, the shoulders' translation, rotations. Without `fingers` the finger joints are
/// left as they are (ENL_LOD_NO_FINGERS). The grip (its last run) and the idle noise
/// (this frame's) are the character's lane `lane` of their blocks.
void ComposeBodyPose(const BodyBinding& body, const animation::BreathingOutput& breathing,
                     const GripBlock& grip, const IdleNoiseRows& noise, int lane, bool fingers,
                     const PoseRefs& pose);

/// Puts the bones ComposeBodyPose writes back to rest: only the fingers, or all of them
/// (breastbone, chest, shoulders, fingers). For the levels of detail that stop writing them.
void RestBodyPose(const BodyBinding& body, bool fingers_only, PoseBuffers& pose);

}  // namespace enliven::runtime
