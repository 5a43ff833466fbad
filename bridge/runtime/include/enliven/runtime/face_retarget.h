// SPDX-FileCopyrightText: 2026 Enliven contributors
// SPDX-License-Identifier: MIT
#pragma once

// Drives a rig's own morphs and expressions from Enliven's face: for rigs that have no
// ARKit targets (a VRM's presets, RobotExpressive's Angry/Sad, VRoid's Fcl_* morphs) or
// whose mapping file asks for it. Built once per rig (rig_mapping.h), run per character
// after the face and the channel expressions are written; the built-in rig has none.
//
// Each output (a rig morph, or one of the file's expressions) is a sum (or max) of terms,
// each a source value through an optional curve times a weight, clamped to [0, 1].
// Expressions then move their morphs by their binds (VRM: weight x bind weight, added,
// clamped), after isBinary and the override rules of VRM 1.0 (expressions that block or
// blend the blink, look-at and mouth groups).

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "enliven/animation/channels.h"
#include "enliven/mood/affect.h"
#include "enliven/mood/curve.h"

namespace enliven::runtime {

/// What a retarget term reads, per character and frame.
enum RetargetSource : uint16_t {
  /// The face channels as Enliven wrote them (after blinks, gaze and expressions): + id.
  kSourceChannel = 0,
  /// The smoothed emotions, + mood::Emotion.
  kSourceEmotion = animation::kMorphChannelCount,
  kSourceFatigue = kSourceEmotion + mood::kEmotionCount,
  kSourcePain,
  kSourcePleasure,  ///< Effective PAD, [-1, 1].
  kSourceArousal,
  kSourceDominance,
  kSourceGazeYawDeg,    ///< Mean eye yaw in the head, degrees, + = the character's left.
  kSourceGazePitchDeg,  ///< Mean eye pitch in the head, degrees, + = up.
  kSourceBlink,         ///< The part of the lids' closure both eyes share: min(L, R).
  kSourceBlinkLeftOnly,   ///< eyeBlinkLeft above the shared part (a wink).
  kSourceBlinkRightOnly,  ///< eyeBlinkRight above the shared part.
  kSourceCount
};

/// The name a mapping file uses for a source ("joy", "eyeBlinkLeft", "gazeYaw"...).
std::string_view RetargetSourceName(uint16_t source);
/// Inverse of RetargetSourceName; kSourceCount when unknown. Case-sensitive.
uint16_t FindRetargetSource(std::string_view name);

/// Which VRM group an expression belongs to, for the override rules.
enum class ExpressionGroup : uint8_t { kOther = 0, kBlink, kLookAt, kMouth };

/// Most expressions one rig's retarget drives (VRM files carry about 20).
inline constexpr int kMaxRetargetExpressions = 128;

struct FaceRetarget {
  struct Term {
    uint16_t source = 0;
    int16_t curve = -1;  ///< Index into curves, -1: the source value as it is.
    float weight = 1.0f;
  };
  struct Output {
    int32_t target = 0;  ///< Rig morph index, or expression index when to_expression.
    uint8_t to_expression = 0;
    uint8_t combine_max = 0;  ///< Terms combine by max instead of sum.
    uint16_t first_term = 0, term_count = 0;
  };
  struct Bind {
    int32_t morph = 0;
    float weight = 1.0f;
  };
  struct Expression {
    uint32_t first_bind = 0, bind_count = 0;
    uint8_t binary = 0;
    ExpressionGroup group = ExpressionGroup::kOther;
    /// VRM 1.0 overrides: 0 none, 1 block, 2 blend (animation::ExpressionOverride).
    uint8_t override_blink = 0, override_look_at = 0, override_mouth = 0;
  };

  std::vector<Term> terms;
  std::vector<Output> outputs;
  std::vector<mood::Curve> curves;
  std::vector<Expression> expressions;
  std::vector<Bind> binds;
  /// Morphs that only the retarget writes: set to 0 before the outputs and binds.
  std::vector<int32_t> reset_morphs;
  /// The retarget reads the gaze sources (costs a little to fill).
  bool reads_gaze = false;

  bool empty() const { return outputs.empty(); }

  /// One character's frame: `sources` has kSourceCount values; `weights` are its rig
  /// morph weights, updated in place. Never allocates.
  void Run(const float* sources, float* weights) const;
};

}  // namespace enliven::runtime
