// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Enliven's channels: the facial morph channels (Apple ARKit blendshape names) and the
// bone roles its controllers drive. Controllers write channels by these ids; binding
// (binding.h) resolves them to a rig's morph and bone indices once, by name.

#include <cstdint>
#include <optional>
#include <string_view>

namespace enliven::animation {

// X-macro so that the enum and the name table cannot drift apart.
// Names: https://developer.apple.com/documentation/arkit/arfaceanchor/blendshapelocation
// "Left"/"Right" are the character's own left and right (as ARKit's are the subject's).
#define ENLIVEN_MORPH_CHANNELS(X)                                                      \
  X(EyeBlinkLeft, "eyeBlinkLeft") X(EyeBlinkRight, "eyeBlinkRight")                    \
  X(EyeWideLeft, "eyeWideLeft") X(EyeWideRight, "eyeWideRight")                        \
  X(EyeSquintLeft, "eyeSquintLeft") X(EyeSquintRight, "eyeSquintRight")                \
  X(EyeLookUpLeft, "eyeLookUpLeft") X(EyeLookUpRight, "eyeLookUpRight")                \
  X(EyeLookDownLeft, "eyeLookDownLeft") X(EyeLookDownRight, "eyeLookDownRight")        \
  X(EyeLookInLeft, "eyeLookInLeft") X(EyeLookInRight, "eyeLookInRight")                \
  X(EyeLookOutLeft, "eyeLookOutLeft") X(EyeLookOutRight, "eyeLookOutRight")            \
  X(BrowDownLeft, "browDownLeft") X(BrowDownRight, "browDownRight")                    \
  X(BrowInnerUp, "browInnerUp")                                                        \
  X(BrowOuterUpLeft, "browOuterUpLeft") X(BrowOuterUpRight, "browOuterUpRight")        \
  X(CheekSquintLeft, "cheekSquintLeft") X(CheekSquintRight, "cheekSquintRight")        \
  X(CheekPuff, "cheekPuff")                                                            \
  X(NoseSneerLeft, "noseSneerLeft") X(NoseSneerRight, "noseSneerRight")                \
  X(MouthSmileLeft, "mouthSmileLeft") X(MouthSmileRight, "mouthSmileRight")            \
  X(MouthFrownLeft, "mouthFrownLeft") X(MouthFrownRight, "mouthFrownRight")            \
  X(MouthPressLeft, "mouthPressLeft") X(MouthPressRight, "mouthPressRight")            \
  X(MouthStretchLeft, "mouthStretchLeft") X(MouthStretchRight, "mouthStretchRight")    \
  X(MouthUpperUpLeft, "mouthUpperUpLeft") X(MouthUpperUpRight, "mouthUpperUpRight")    \
  X(MouthLowerDownLeft, "mouthLowerDownLeft") X(MouthLowerDownRight, "mouthLowerDownRight") \
  X(MouthDimpleLeft, "mouthDimpleLeft") X(MouthDimpleRight, "mouthDimpleRight")        \
  X(MouthLeft, "mouthLeft") X(MouthRight, "mouthRight")                                \
  X(MouthClose, "mouthClose") X(MouthFunnel, "mouthFunnel") X(MouthPucker, "mouthPucker") \
  X(MouthRollUpper, "mouthRollUpper") X(MouthRollLower, "mouthRollLower")              \
  X(MouthShrugUpper, "mouthShrugUpper") X(MouthShrugLower, "mouthShrugLower")          \
  X(JawOpen, "jawOpen") X(JawForward, "jawForward") X(JawLeft, "jawLeft")              \
  X(JawRight, "jawRight") X(TongueOut, "tongueOut")

enum class MorphChannel : uint16_t {
#define ENLIVEN_X(id, name) k##id,
  ENLIVEN_MORPH_CHANNELS(ENLIVEN_X)
#undef ENLIVEN_X
  kCount
};
inline constexpr int kMorphChannelCount = static_cast<int>(MorphChannel::kCount);

// Bone roles. Names follow the VRM 1.0 humanoid bone names where VRM has the bone
// (https://github.com/vrm-c/vrm-specification, VRMC_vrm-1.0/humanoid.md), so VRM rigs bind
// as they are; `root`, `breastbone` and the biceps helpers are Enliven's own.
#define ENLIVEN_BONE_ROLES(X)                                                          \
  X(Root, "root") X(Hips, "hips") X(Spine, "spine") X(Chest, "chest")                  \
  X(Breastbone, "breastbone") X(Neck, "neck") X(Head, "head") X(Jaw, "jaw")            \
  X(LeftEye, "leftEye") X(RightEye, "rightEye")                                        \
  X(LeftShoulder, "leftShoulder") X(RightShoulder, "rightShoulder")                    \
  X(LeftUpperArm, "leftUpperArm") X(RightUpperArm, "rightUpperArm")                    \
  X(LeftBiceps, "leftBiceps") X(RightBiceps, "rightBiceps")                            \
  X(LeftLowerArm, "leftLowerArm") X(RightLowerArm, "rightLowerArm")                    \
  X(LeftHand, "leftHand") X(RightHand, "rightHand")                                    \
  X(LeftThumbMetacarpal, "leftThumbMetacarpal")                                        \
  X(LeftThumbProximal, "leftThumbProximal") X(LeftThumbDistal, "leftThumbDistal")      \
  X(LeftIndexProximal, "leftIndexProximal")                                            \
  X(LeftIndexIntermediate, "leftIndexIntermediate")                                    \
  X(LeftIndexDistal, "leftIndexDistal")                                                \
  X(LeftMiddleProximal, "leftMiddleProximal")                                          \
  X(LeftMiddleIntermediate, "leftMiddleIntermediate")                                  \
  X(LeftMiddleDistal, "leftMiddleDistal")                                              \
  X(LeftRingProximal, "leftRingProximal")                                              \
  X(LeftRingIntermediate, "leftRingIntermediate")                                      \
  X(LeftRingDistal, "leftRingDistal")                                                  \
  X(LeftLittleProximal, "leftLittleProximal")                                          \
  X(LeftLittleIntermediate, "leftLittleIntermediate")                                  \
  X(LeftLittleDistal, "leftLittleDistal")                                              \
  X(RightThumbMetacarpal, "rightThumbMetacarpal")                                      \
  X(RightThumbProximal, "rightThumbProximal") X(RightThumbDistal, "rightThumbDistal")  \
  X(RightIndexProximal, "rightIndexProximal")                                          \
  X(RightIndexIntermediate, "rightIndexIntermediate")                                  \
  X(RightIndexDistal, "rightIndexDistal")                                              \
  X(RightMiddleProximal, "rightMiddleProximal")                                        \
  X(RightMiddleIntermediate, "rightMiddleIntermediate")                                \
  X(RightMiddleDistal, "rightMiddleDistal")                                            \
  X(RightRingProximal, "rightRingProximal")                                            \
  X(RightRingIntermediate, "rightRingIntermediate")                                    \
  X(RightRingDistal, "rightRingDistal")                                                \
  X(RightLittleProximal, "rightLittleProximal")                                        \
  X(RightLittleIntermediate, "rightLittleIntermediate")                                \
  X(RightLittleDistal, "rightLittleDistal")

enum class BoneRole : uint16_t {
#define ENLIVEN_X(id, name) k##id,
  ENLIVEN_BONE_ROLES(ENLIVEN_X)
#undef ENLIVEN_X
  kCount
};
inline constexpr int kBoneRoleCount = static_cast<int>(BoneRole::kCount);

/// Canonical names (the built-in character uses exactly these).
std::string_view MorphChannelName(MorphChannel channel);
std::string_view BoneRoleName(BoneRole role);
/// Exact-name reverse lookups.
std::optional<MorphChannel> FindMorphChannel(std::string_view name);
std::optional<BoneRole> FindBoneRole(std::string_view name);

}  // namespace enliven::animation
