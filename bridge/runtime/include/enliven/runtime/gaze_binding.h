// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// What the gaze needs to know about a rig, computed once when the rig is added: which
// bones form the gaze chain (neck, head, eyes) and where they sit in the space of the
// chain's parent, and which eyeLook/eyeBlink/eyeWide morphs exist.
//
// All geometry is in "chain-parent space" P: the rigid rest frame (position and rotation,
// no scale) of the bone the neck hangs from (the chest on the built-in rig), or of the
// head's parent when there is no neck. Distances in P are model units (metres for glTF),
// whatever scale the rig's hierarchy carries (a Mixamo armature's 0.01, say): vergence,
// eye placement and fixation distances are human sizes only in those units. The look-at
// solve, the eye-head split and the eye aim all work there.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "enliven/animation/binding.h"
#include "enliven/animation/rig.h"

namespace enliven::runtime {

enum GazeJoint : int { kGazeNeck = 0, kGazeHead, kGazeLeftEye, kGazeRightEye, kGazeJointCount };

/// The eyeLook morphs in the order the gaze writes them.
enum GazeMorph : int {
  kLookUpLeft = 0,
  kLookUpRight,
  kLookDownLeft,
  kLookDownRight,
  kLookInLeft,
  kLookInRight,
  kLookOutLeft,
  kLookOutRight,
  kEyeWideLeft,
  kEyeWideRight,
  kGazeMorphCount
};

struct GazeBinding {
  /// Offset slot per joint (the scratch slot when the rig lacks it) and whether bound.
  std::array<int16_t, kGazeJointCount> slot{};
  std::array<uint8_t, kGazeJointCount> bound{};
  /// Offset slot of the chain parent when Enliven drives it (its rotation offset, e.g.
  /// breathing and noise on the chest, moves P), else the scratch slot.
  int16_t parent_slot = 0;
  uint8_t parent_driven = 0;
  /// Rigid rest model matrix of the chain parent, P (identity: the chain hangs from the
  /// root), and its rotation: model-space directions d are rotation^-1 * d in P.
  glm::mat4 parent_model{1.0f};
  glm::quat parent_rotation{1.0f, 0.0f, 0.0f, 0.0f};
  /// The scale the chain parent's full rest model matrix carries on top of P (its column
  /// lengths): a world matrix the engine gives for the parent bone itself is divided by it.
  glm::vec3 parent_scale{1.0f};
  /// Rest rotation of each joint's frame relative to P: a rotation q about P's axes is
  /// the bone-local offset conj(frame) * q * frame.
  std::array<glm::quat, kGazeJointCount> frame{};
  /// Every frame is the identity (rigs built from translations, like the built-in one and
  /// VRM's normalised bones): the per-frame pass skips the conjugations.
  uint8_t frames_identity = 1;
  /// Rest positions in P: the neck and head pivots, the eye centres and their midpoint
  /// (the look-at pivot). Without eye bones the eyes are placed in front of the head:
  /// at the file's look-at offset (VRM) when it has one, else at adult proportions.
  glm::vec3 neck_pivot{0.0f}, head_pivot{0.0f};
  std::array<glm::vec3, 2> eye{};
  glm::vec3 eye_mid{0.0f};
  float ipd = 0.0f;  ///< Distance between the eye centres, P units.
  /// Weight index per GazeMorph (the channel's own slot after the rig's weights when unbound).
  std::array<int32_t, kGazeMorphCount> morph{};
  uint8_t has_eye_bones = 0;   ///< Both eyes bound as bones.
  uint8_t has_eye_morphs = 0;  ///< All eight eyeLook morphs exist.
};

/// `driven_bones` are the rig bone indices of a character's offsets, in order (the
/// scratch slot is driven_bones.size()).
/// `facing` is the rig's model-space facing (binding.h's DetectFacing): eyes placed for a
/// rig without eye bones go in front of the head along it.
GazeBinding MakeGazeBinding(const animation::Rig& rig, const animation::RigBinding& binding,
                            const std::vector<int32_t>& driven_bones,
                            const animation::RigFacing& facing);

}  // namespace enliven::runtime
